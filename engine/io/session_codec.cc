#include "engine/io/session_codec.h"

namespace classmate::io {

void EncodeState(const WorldState& s, ByteWriter* w) {
  w->Put(s.stamp);
  w->PutPose(s.map_from_base);
  w->Put(s.linear_velocity);
  w->Put(s.angular_velocity);
  w->Put(static_cast<std::uint8_t>(s.bumped ? 1 : 0));
  w->Put(static_cast<std::uint32_t>(s.agents.size()));
  for (const AgentTruth& a : s.agents) {
    w->Put(static_cast<std::int32_t>(a.object_id));
    w->PutPose(a.map_from_agent);
    w->Put(a.velocity.x());
    w->Put(a.velocity.y());
    w->Put(a.radius);
    w->Put(a.height);
  }
}

bool DecodeState(ByteReader* r, WorldState* s) {
  std::uint8_t bumped = 0;
  std::uint32_t n = 0;
  if (!(r->Get(&s->stamp) && r->GetPose(&s->map_from_base) && r->Get(&s->linear_velocity) &&
        r->Get(&s->angular_velocity) && r->Get(&bumped) && r->Get(&n)) || n > 100000) {
    return false;
  }
  s->bumped = bumped != 0;
  s->agents.resize(n);
  for (AgentTruth& a : s->agents) {
    std::int32_t id = 0;
    double vx = 0, vy = 0;
    if (!(r->Get(&id) && r->GetPose(&a.map_from_agent) && r->Get(&vx) && r->Get(&vy) &&
          r->Get(&a.radius) && r->Get(&a.height))) {
      return false;
    }
    a.object_id = id;
    a.velocity = {vx, vy};
  }
  return r->done();
}

void EncodeOdometry(const OdometryReading& o, ByteWriter* w) {
  w->Put(o.stamp);
  w->PutPose(o.odom_from_base);
  w->Put(o.linear_velocity);
  w->Put(o.angular_velocity);
}

bool DecodeOdometry(ByteReader* r, OdometryReading* o) {
  return r->Get(&o->stamp) && r->GetPose(&o->odom_from_base) && r->Get(&o->linear_velocity) &&
         r->Get(&o->angular_velocity) && r->done();
}

void EncodeScan(const LaserScan& s, const ScanTruth* truth, ByteWriter* w) {
  w->Put(s.stamp);
  for (const float f : {s.angle_min, s.angle_max, s.angle_increment, s.time_increment, s.scan_time,
                        s.range_min, s.range_max}) {
    w->Put(f);
  }
  w->PutArray(s.ranges);
  w->PutArray(s.intensities);
  w->Put(static_cast<std::uint8_t>(truth ? 1 : 0));
  if (!truth) return;
  w->PutPose(truth->map_from_base);
  w->PutPose(truth->map_from_laser);
  w->PutArray(truth->object_ids);
  w->PutArray(truth->classes);
  w->PutArray(truth->true_ranges);
  w->PutArray(truth->outcomes);
}

bool DecodeScan(ByteReader* r, LaserScan* s, ScanTruth* truth, bool* has_truth) {
  std::uint8_t flag = 0;
  if (!(r->Get(&s->stamp) && r->Get(&s->angle_min) && r->Get(&s->angle_max) &&
        r->Get(&s->angle_increment) && r->Get(&s->time_increment) && r->Get(&s->scan_time) &&
        r->Get(&s->range_min) && r->Get(&s->range_max) && r->GetArray(&s->ranges) &&
        r->GetArray(&s->intensities) && r->Get(&flag))) {
    return false;
  }
  if (!s->intensities.empty() && s->intensities.size() != s->ranges.size()) return false;
  *has_truth = flag != 0;
  if (!*has_truth) return r->done();
  const std::size_t n = s->ranges.size();
  return r->GetPose(&truth->map_from_base) && r->GetPose(&truth->map_from_laser) &&
         r->GetArray(&truth->object_ids) && r->GetArray(&truth->classes) &&
         r->GetArray(&truth->true_ranges) && r->GetArray(&truth->outcomes) &&
         truth->object_ids.size() == n && truth->classes.size() == n &&
         truth->true_ranges.size() == n && truth->outcomes.size() == n && r->done();
}

void EncodeRgbd(const RgbdFrame& f, const FrameTruth* truth, ByteWriter* w) {
  w->Put(f.stamp);
  w->Put(static_cast<std::int32_t>(f.intrinsics.width));
  w->Put(static_cast<std::int32_t>(f.intrinsics.height));
  w->Put(f.intrinsics.fx);
  w->Put(f.intrinsics.fy);
  w->Put(f.intrinsics.cx);
  w->Put(f.intrinsics.cy);
  w->Put(f.depth_scale);
  w->PutArray(f.rgb);
  w->PutArray(f.depth);
  w->Put(static_cast<std::uint8_t>(truth ? 1 : 0));
  if (!truth) return;
  w->PutPose(truth->map_from_base);
  const Eigen::Matrix4d m = truth->map_from_camera.matrix();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) w->Put(m(r, c));
  w->PutArray(truth->object_ids);
  w->PutArray(truth->classes);
}

bool DecodeRgbd(ByteReader* r, RgbdFrame* f, FrameTruth* truth, bool* has_truth) {
  std::int32_t width = 0, height = 0;
  std::uint8_t flag = 0;
  if (!(r->Get(&f->stamp) && r->Get(&width) && r->Get(&height) && r->Get(&f->intrinsics.fx) &&
        r->Get(&f->intrinsics.fy) && r->Get(&f->intrinsics.cx) && r->Get(&f->intrinsics.cy) &&
        r->Get(&f->depth_scale) && r->GetArray(&f->rgb) && r->GetArray(&f->depth) && r->Get(&flag))) {
    return false;
  }
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384) return false;
  f->intrinsics.width = width;
  f->intrinsics.height = height;
  const auto n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (f->rgb.size() != 3 * n || f->depth.size() != n) return false;
  *has_truth = flag != 0;
  if (!*has_truth) return r->done();
  if (!r->GetPose(&truth->map_from_base)) return false;
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  for (int row = 0; row < 3; ++row)
    for (int c = 0; c < 4; ++c)
      if (!r->Get(&m(row, c))) return false;
  truth->map_from_camera.matrix() = m;
  return r->GetArray(&truth->object_ids) && r->GetArray(&truth->classes) &&
         truth->object_ids.size() == n && truth->classes.size() == n && r->done();
}

void EncodeCommand(const VelocityCommand& c, ByteWriter* w) {
  w->Put(c.stamp);
  w->Put(c.linear);
  w->Put(c.angular);
}

bool DecodeCommand(ByteReader* r, VelocityCommand* c) {
  return r->Get(&c->stamp) && r->Get(&c->linear) && r->Get(&c->angular) && r->done();
}

}  // namespace classmate::io
