#include "net/sim_base.h"

namespace classmate::net {

BaseDescription DescribeBase(const sim::DiffDriveParams& base) {
  BaseDescription d;
  d.footprint = DiscFootprint(base.footprint_radius);
  d.max_linear_speed = base.max_linear_speed;
  d.max_angular_speed = base.max_angular_speed;
  d.max_linear_decel = base.max_linear_decel;
  d.command_latency = base.command_latency;
  return d;
}

}  // namespace classmate::net
