#include "engine/slam/global_slam.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <stdexcept>

#include "engine/slam/consistency_check.h"
#include "engine/slam/loop_closure.h"
#include "engine/slam/submap_trimmer.h"

namespace classmate::slam {

struct GlobalSlam::Impl {
  struct Node {
    std::shared_ptr<const NodeData> data;  // released once its loop search is done
    double stamp = 0.0;
    Rigid2 local_from_base;
    Rigid2 odom_from_base;
    bool has_odometry = false;
    bool after_break = false;  // only odometry links it to the node before
    double odom_path = 0.0;    // metres odometry drove from the node before
    Eigen::Vector2d weak_axis = Eigen::Vector2d::Zero();  // base frame (NodeData::weak_axis)
    int vertex = -1;
    std::vector<int> submaps;
  };
  struct SubmapEntry {
    int vertex = -1;
    Rigid2 local_from_submap;
    LoopSubmap loop;  // grid, precomputation, search bookkeeping (once finished)
    int segment = 0;  // of the trajectory (between breaks in local tracking)
    std::vector<int> nodes;
    bool present = false;
  };

  Impl(const SlamConfig& c, const Rigid2& initial) : config(c), initial_map_from_local(initial), loops(c) {}

  Node& node(int id) {
    const auto it = nodes.find(id);
    if (it == nodes.end()) throw std::out_of_range("GlobalSlam: no node " + std::to_string(id));
    return it->second;
  }
  const Node& node(int id) const { return const_cast<Impl*>(this)->node(id); }

  // The root of a trajectory segment's union-find tree.
  int Segment(int s) {
    while (segment_parent[static_cast<std::size_t>(s)] != s) {
      int& parent = segment_parent[static_cast<std::size_t>(s)];
      parent = segment_parent[static_cast<std::size_t>(parent)];  // path halving
      s = parent;
    }
    return s;
  }

  Rigid2 MapFromLocal() const {
    if (newest_submap < 0) return initial_map_from_local;
    const SubmapEntry& s = submaps[static_cast<std::size_t>(newest_submap)];
    return graph.pose(s.vertex) * s.local_from_submap.inverse();
  }

  void AddSubmapIfNew(const SubmapRef& ref) {
    if (ref.id < static_cast<int>(submaps.size()) && submaps[static_cast<std::size_t>(ref.id)].present) return;
    if (ref.id >= static_cast<int>(submaps.size())) submaps.resize(static_cast<std::size_t>(ref.id) + 1);
    SubmapEntry& e = submaps[static_cast<std::size_t>(ref.id)];
    // On a resumed map the new trajectory's first submap anchors it until a
    // closure ties it to the saved map (its gauge would float otherwise).
    const bool anchor = first_new_submap > 0 && newest_submap < 0;
    e.vertex = graph.AddVertex(MapFromLocal() * ref.local_from_submap, anchor);
    if (anchor) anchor_vertex = e.vertex;
    e.local_from_submap = ref.local_from_submap;
    e.segment = current_segment;
    e.present = true;
    newest_submap = std::max(newest_submap, ref.id);
    ++stats.submaps;
  }

  void AddLocalConstraints(int id, const InsertionResult& insertion) {
    Node& n = node(id);
    for (const SubmapRef& ref : insertion.submaps) {
      SubmapEntry& e = submaps[static_cast<std::size_t>(ref.id)];
      e.nodes.push_back(id);
      n.submaps.push_back(ref.id);
      // The node's pose in the submap, as local SLAM found it.
      PoseConstraint c;
      c.from = e.vertex;
      c.to = n.vertex;
      c.from_from_to = Between(e.local_from_submap, n.local_from_base);
      c.translation_sigma = config.local_translation_sigma;
      c.rotation_sigma = config.local_rotation_sigma;
      WeakenAlongScanAxis(n, &c);
      c.kind = "local";
      graph.AddConstraint(c);
    }
    if (previous_node < 0) return;
    const Node& p = node(previous_node);
    if (n.has_odometry && p.has_odometry) {
      // Odometry between consecutive nodes: weak, but it bridges featureless
      // stretches; robust, because odometry glitches.
      PoseConstraint c;
      c.from = p.vertex;
      c.to = n.vertex;
      c.from_from_to = Between(p.odom_from_base, n.odom_from_base);
      const OdometrySigmas sigmas =
          OdometryLinkSigmas(config, c.from_from_to.translation().norm(), n.odom_path, n.after_break);
      c.translation_sigma = sigmas.translation;
      c.rotation_sigma = sigmas.rotation;
      c.huber_scale = config.odometry_huber_scale;
      c.kind = "odometry";
      graph.AddConstraint(c);
    }
  }

  // Loop closure (seed 001 step 12 needs them): finished submaps near the
  // node in the graph, searched and verified by LoopClosureSearch.
  void SearchLoopClosures(int id) {
    Node& n = node(id);
    if (!config.loop_from_degenerate_scans && n.weak_axis.squaredNorm() > 0.0) {
      ++stats.degenerate_nodes_unsearched;
      return;
    }
    const Rigid2 map_from_node = graph.pose(n.vertex);
    std::vector<LoopCandidate> candidates;
    for (std::size_t s = 0; s < submaps.size(); ++s) {
      SubmapEntry& e = submaps[s];
      if (!e.present || !e.loop.finished()) continue;
      if (std::find(n.submaps.begin(), n.submaps.end(), static_cast<int>(s)) != n.submaps.end()) continue;
      LoopCandidate c;
      c.submap = static_cast<int>(s);
      c.loop = &e.loop;
      c.map_from_submap = graph.pose(e.vertex);
      c.local_from_submap = e.local_from_submap;
      c.across_break = Segment(e.segment) != Segment(current_segment);
      candidates.push_back(c);
    }
    bool large_correction = false;
    const LoopClosureSearch::Verifier verify = [this](const std::vector<LoopConstraint>& pair) {
      return VerifyAndAdd(pair);
    };
    for (const LoopConstraint& found :
         loops.Search(id, *n.data, map_from_node, n.submaps, &candidates, verify, &stats)) {
      graph.AddConstraint(LoopPoseConstraint(found));
      large_correction = large_correction || ReleaseAnchor(found);
    }
    // The map had drifted beyond the smallest window: correct it now, so
    // that the next nodes' searches start from the right place.
    if (large_correction) {
      Optimize(config.optimize_iterations);
      nodes_since_optimization = 0;
    }
  }

  // A scan that could not place its node along an axis (a bare corridor)
  // says nothing there, whatever it was matched against: its local and loop
  // constraints are weak along it, and odometry and the camera decide.
  void WeakenAlongScanAxis(const Node& n, PoseConstraint* c) const {
    if (!(n.weak_axis.squaredNorm() > 0.0)) return;
    c->weak_axis = Eigen::Rotation2Dd(c->from_from_to.theta) * n.weak_axis;
    c->weak_sigma = config.degenerate_translation_sigma;
  }

  PoseConstraint LoopPoseConstraint(const LoopConstraint& found) {
    PoseConstraint c;
    c.from = submaps[static_cast<std::size_t>(found.submap)].vertex;
    c.to = node(found.node).vertex;
    c.from_from_to = found.submap_from_node;
    c.translation_sigma = config.loop_translation_sigma;
    c.rotation_sigma = config.loop_rotation_sigma;
    c.huber_scale = config.loop_huber_scale;
    WeakenAlongScanAxis(node(found.node), &c);
    c.kind = found.global ? "global" : "loop";
    return c;
  }

  // A closure with the saved map frees a resumed trajectory's anchor.
  bool ReleaseAnchor(const LoopConstraint& found) {
    if (anchor_vertex < 0 || found.submap >= first_new_submap) return false;
    graph.SetFixed(anchor_vertex, false);
    anchor_vertex = -1;
    return true;
  }

  // Two matches that agree can still both be wrong (consistency_check.h):
  // the pair goes into the graph only if the graph agrees with it.
  bool VerifyAndAdd(const std::vector<LoopConstraint>& pair) {
    std::vector<PoseConstraint> constraints;
    for (const LoopConstraint& c : pair) constraints.push_back(LoopPoseConstraint(c));
    // A pair that ties a resumed trajectory to the saved map may move its anchor.
    const int anchor = anchor_vertex;
    for (const LoopConstraint& c : pair) ReleaseAnchor(c);
    ConsistencyCheck check;
    check.outlier_sigmas = config.loop_verify_outlier_sigmas;
    check.settle_iterations = config.optimize_iterations;
    check.iterations = config.loop_verify_iterations;
    const auto start = std::chrono::steady_clock::now();
    const ConsistencyResult result = AddIfConsistent(&graph, constraints, check);
    stats.last_optimization_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    stats.optimizations += 2;
    nodes_since_optimization = 0;
    if (!result.accepted) {
      if (anchor >= 0 && anchor_vertex < 0) {
        graph.SetFixed(anchor, true);
        anchor_vertex = anchor;
      }
      return false;
    }
    // The segments the pair links are one rigid piece of map from now on.
    for (const LoopConstraint& c : pair) {
      segment_parent[static_cast<std::size_t>(Segment(submaps[static_cast<std::size_t>(c.submap)].segment))] =
          Segment(current_segment);
    }
    return true;
  }

  // Removes the finished submaps newer ones cover (submap_trimmer.h), and
  // the nodes that were in them only.
  void Trim() {
    std::vector<TrimCandidate> candidates;
    for (std::size_t i = 0; i < submaps.size(); ++i) {
      const SubmapEntry& e = submaps[i];
      // The map's origin (the graph's fixed vertex) and a resumed
      // trajectory's anchor stay.
      if (!e.present || !e.loop.finished() || e.vertex == 0 || e.vertex == anchor_vertex) continue;
      candidates.push_back({static_cast<int>(i), graph.pose(e.vertex) * e.local_from_submap.inverse(),
                            &e.loop.submap()->grid(0)});
    }
    const std::vector<int> redundant =
        RedundantSubmaps(std::move(candidates), config.trim_fresh_submaps, config.trim_min_fresh_area,
                         config.trim_cell_size);
    if (redundant.empty()) return;
    auto frozen = std::make_shared<std::vector<slam::NodePose>>(*trimmed_nodes);
    for (int id : redundant) {
      SubmapEntry& e = submaps[static_cast<std::size_t>(id)];
      graph.RemoveVertex(e.vertex);
      e.present = false;
      e.loop = LoopSubmap();
      ++stats.trimmed_submaps;
      --stats.submaps;
      for (int n : e.nodes) {
        const auto it = nodes.find(n);
        if (it == nodes.end()) continue;
        Node& node = it->second;
        node.submaps.erase(std::remove(node.submaps.begin(), node.submaps.end(), id), node.submaps.end());
        if (!node.submaps.empty()) continue;
        frozen->push_back({n, node.stamp, graph.pose(node.vertex)});
        graph.RemoveVertex(node.vertex);
        loops.ForgetNode(n);
        nodes.erase(it);  // its frozen pose is all the trajectory keeps of it
        ++stats.trimmed_nodes;
        --stats.nodes;
      }
      std::vector<int>().swap(e.nodes);
    }
    trimmed_nodes = std::move(frozen);
  }

  void Optimize(int iterations) {
    const auto start = std::chrono::steady_clock::now();
    graph.Optimize(iterations);
    stats.last_optimization_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ++stats.optimizations;
  }

  SlamConfig config;
  Rigid2 initial_map_from_local;
  PoseGraph graph;
  LoopClosureSearch loops;
  // By node id: the nodes in the graph. Trimmed ones leave (revisits must
  // not grow the graph's memory), so ids have gaps; node_id_end is one past
  // the largest id ever held.
  std::map<int, Node> nodes;
  int node_id_end = 0;
  std::vector<SubmapEntry> submaps; // by submap id
  int newest_submap = -1;  // of the current trajectory
  int previous_node = -1;
  int first_new_submap = 0;  // ids below are a saved map's
  int first_new_node = 0;
  int anchor_vertex = -1;    // the fixed first submap of a resumed trajectory
  // Segments of the trajectory between breaks in local tracking, as a
  // union-find forest: a segment hangs on odometry alone until a verified
  // closure joins it to an older one.
  std::vector<int> segment_parent = {0};
  int current_segment = 0;
  std::shared_ptr<const std::vector<slam::NodePose>> trimmed_nodes = std::make_shared<const std::vector<slam::NodePose>>();
  int nodes_since_optimization = 0;
  GlobalStats stats;
};

OdometrySigmas OdometryLinkSigmas(const SlamConfig& config, double chord, double path, bool across_break) {
  const auto link = [&config](double d) {
    return OdometrySigmas{config.odometry_translation_sigma + config.odometry_translation_sigma_per_m * d,
                          config.odometry_rotation_sigma + config.odometry_rotation_sigma_per_m * d};
  };
  if (!across_break) return link(chord);
  // Odometry's path, never shorter than the chord between its ends.
  const double driven = std::max(chord, path);
  const double step = config.node_min_distance > 0.0 ? std::min(driven, config.node_min_distance) : driven;
  const double links = step > 0.0 ? std::max(1.0, driven / step) : 1.0;
  const OdometrySigmas one = link(step);
  OdometrySigmas chain;
  chain.rotation = std::sqrt(links) * one.rotation;
  chain.translation =
      std::sqrt(links * one.translation * one.translation + driven * driven * chain.rotation * chain.rotation / 3.0);
  return chain;
}

GlobalSlam::GlobalSlam(const SlamConfig& config, const Rigid2& map_from_local)
    : impl_(std::make_unique<Impl>(config, map_from_local)) {}
GlobalSlam::~GlobalSlam() = default;

void GlobalSlam::AddInsertion(const InsertionResult& insertion) {
  Impl& m = *impl_;
  const auto start = std::chrono::steady_clock::now();
  const NodeData& data = *insertion.node;
  if (data.after_break) {
    m.current_segment = static_cast<int>(m.segment_parent.size());
    m.segment_parent.push_back(m.current_segment);
  }
  for (const SubmapRef& ref : insertion.submaps) m.AddSubmapIfNew(ref);
  Impl::Node& n = m.nodes[data.id];
  m.node_id_end = std::max(m.node_id_end, data.id + 1);
  n.data = insertion.node;
  n.stamp = data.stamp;
  n.local_from_base = data.local_from_base;
  n.odom_from_base = data.odom_from_base;
  n.has_odometry = data.has_odometry;
  n.after_break = data.after_break;
  n.odom_path = data.odom_path;
  n.weak_axis = data.weak_axis;
  n.vertex = m.graph.AddVertex(m.MapFromLocal() * data.local_from_base);
  ++m.stats.nodes;
  m.AddLocalConstraints(data.id, insertion);
  m.previous_node = data.id;

  for (const auto& [id, submap] : insertion.finished) {
    Impl::SubmapEntry& e = m.submaps.at(static_cast<std::size_t>(id));
    e.loop.SetFinished(submap, m.config.loop_branch_depth);
  }
  if (!insertion.finished.empty() && m.config.trim_fresh_submaps > 0) m.Trim();
  if (data.id % std::max(1, m.config.loop_every_n_nodes) == 0) m.SearchLoopClosures(data.id);
  // Loop closure was this node's last use of its points.
  n.data.reset();
  if (++m.nodes_since_optimization >= m.config.optimize_every_n_nodes) {
    m.Optimize(m.config.optimize_iterations);
    m.nodes_since_optimization = 0;
  }
  m.stats.busy_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

bool GlobalSlam::AddRelativeConstraint(int node_from, int node_to, const Rigid2& relative,
                                       double translation_sigma, double rotation_sigma, double huber_scale) {
  Impl& m = *impl_;
  if (!HasNode(node_from) || !HasNode(node_to) || node_from == node_to) return false;
  PoseConstraint c;
  c.from = m.node(node_from).vertex;
  c.to = m.node(node_to).vertex;
  c.from_from_to = relative;
  c.translation_sigma = translation_sigma;
  c.rotation_sigma = rotation_sigma;
  c.huber_scale = huber_scale;
  c.kind = "visual";
  m.graph.AddConstraint(c);
  ++m.stats.visual_constraints;
  return true;
}

void GlobalSlam::Optimize(int max_iterations) {
  const auto start = std::chrono::steady_clock::now();
  impl_->Optimize(max_iterations);
  impl_->stats.busy_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

bool GlobalSlam::HasNode(int node) const {
  return impl_->nodes.count(node) > 0;
}

Rigid2 GlobalSlam::NodePose(int node) const { return impl_->graph.pose(impl_->node(node).vertex); }

Rigid2 GlobalSlam::MapFromLocal() const { return impl_->MapFromLocal(); }

std::shared_ptr<const Submap> GlobalSlam::FinishedSubmap(int id) const {
  if (id < 0 || static_cast<std::size_t>(id) >= impl_->submaps.size()) return nullptr;
  const Impl::SubmapEntry& e = impl_->submaps[static_cast<std::size_t>(id)];
  return e.present ? e.loop.submap() : nullptr;
}

void GlobalSlam::Restore(const MapArchive& archive) {
  Impl& m = *impl_;
  if (!m.nodes.empty() || !m.submaps.empty()) throw std::invalid_argument("GlobalSlam::Restore: the graph is not empty");
  std::vector<int> submap_vertex, node_vertex;
  for (const ArchivedSubmap& a : archive.submaps) {
    if (a.id < 0 || a.id > 10000000 || a.cells.size() != a.limits.num_cells()) {
      throw std::invalid_argument("saved map: submap " + std::to_string(a.id) + " is inconsistent");
    }
    if (a.id >= static_cast<int>(m.submaps.size())) m.submaps.resize(static_cast<std::size_t>(a.id) + 1);
    Impl::SubmapEntry& e = m.submaps[static_cast<std::size_t>(a.id)];
    if (e.present) throw std::invalid_argument("saved map: submap " + std::to_string(a.id) + " twice");
    e.vertex = m.graph.AddVertex(a.map_from_submap);
    e.local_from_submap = a.local_from_submap;
    e.loop.SetFinished(Submap::Restore(a.local_from_submap, ProbabilityGrid::FromCells(a.limits, a.cells),
                                       a.num_insertions),
                       m.config.loop_branch_depth);
    e.present = true;
    ++m.stats.submaps;
    m.first_new_submap = std::max(m.first_new_submap, a.id + 1);
  }
  for (const ArchivedNode& a : archive.nodes) {
    if (a.id < 0 || a.id > 100000000) throw std::invalid_argument("saved map: bad node id " + std::to_string(a.id));
    const auto [at, fresh] = m.nodes.try_emplace(a.id);
    if (!fresh) throw std::invalid_argument("saved map: node " + std::to_string(a.id) + " twice");
    m.node_id_end = std::max(m.node_id_end, a.id + 1);
    Impl::Node& n = at->second;
    n.stamp = a.stamp;
    n.local_from_base = a.local_from_base;
    n.vertex = m.graph.AddVertex(a.map_from_base);
    for (int s : a.submaps) {
      if (s < 0 || s >= static_cast<int>(m.submaps.size()) || !m.submaps[static_cast<std::size_t>(s)].present) {
        throw std::invalid_argument("saved map: node " + std::to_string(a.id) + " names a missing submap");
      }
      n.submaps.push_back(s);
      m.submaps[static_cast<std::size_t>(s)].nodes.push_back(a.id);
    }
    ScanDescriptor signature;
    if (a.signature.size() == signature.bins.size()) {
      std::copy(a.signature.begin(), a.signature.end(), signature.bins.begin());
      signature.points = 1;
      m.loops.AddSavedPlace(a.id, signature, a.local_from_base, a.submaps);
    }
    ++m.stats.nodes;
    m.first_new_node = std::max(m.first_new_node, a.id + 1);
  }
  for (const ArchivedConstraint& a : archive.constraints) {
    auto vertex = [&m](const ArchivedVertex& v) {
      if (v.submap) {
        if (v.id < 0 || v.id >= static_cast<int>(m.submaps.size()) || !m.submaps[static_cast<std::size_t>(v.id)].present) {
          throw std::invalid_argument("saved map: a constraint names a missing submap");
        }
        return m.submaps[static_cast<std::size_t>(v.id)].vertex;
      }
      return m.node(v.id).vertex;
    };
    PoseConstraint c;
    c.from = vertex(a.from);
    c.to = vertex(a.to);
    c.from_from_to = a.from_from_to;
    c.translation_sigma = a.translation_sigma;
    c.rotation_sigma = a.rotation_sigma;
    c.huber_scale = a.huber_scale;
    c.weak_axis = a.weak_axis;
    c.weak_sigma = a.weak_sigma;
    c.kind = a.kind;
    m.graph.AddConstraint(c);
  }
}

int GlobalSlam::next_node_id() const { return std::max(impl_->first_new_node, impl_->node_id_end); }
int GlobalSlam::next_submap_id() const {
  return std::max(impl_->first_new_submap, static_cast<int>(impl_->submaps.size()));
}

MapArchive GlobalSlam::Export() const {
  const Impl& m = *impl_;
  MapArchive a;
  a.resolution = m.config.resolution;
  std::vector<ArchivedVertex> owner(static_cast<std::size_t>(m.graph.num_vertices()) + m.nodes.size() + m.submaps.size());
  auto own = [&owner](int vertex, bool submap, int id) {
    if (static_cast<std::size_t>(vertex) >= owner.size()) owner.resize(static_cast<std::size_t>(vertex) + 1);
    owner[static_cast<std::size_t>(vertex)] = {submap, id};
  };
  for (std::size_t i = 0; i < m.submaps.size(); ++i) {
    const Impl::SubmapEntry& e = m.submaps[i];
    if (!e.present) continue;
    own(e.vertex, true, static_cast<int>(i));
    ArchivedSubmap s;
    s.id = static_cast<int>(i);
    s.map_from_submap = m.graph.pose(e.vertex);
    s.local_from_submap = e.local_from_submap;
    if (e.loop.finished()) {
      const ProbabilityGrid& g = e.loop.submap()->grid(0);
      s.num_insertions = e.loop.submap()->num_insertions();
      s.limits = g.limits();
      s.cells = g.cells();
    }
    a.submaps.push_back(std::move(s));
  }
  for (const auto& [id, n] : m.nodes) {
    own(n.vertex, false, id);
    ArchivedNode node;
    node.id = id;
    node.stamp = n.stamp;
    node.map_from_base = m.graph.pose(n.vertex);
    node.local_from_base = n.local_from_base;
    node.submaps = n.submaps;
    if (const ScanDescriptor* d = m.loops.Signature(node.id)) node.signature.assign(d->bins.begin(), d->bins.end());
    a.nodes.push_back(std::move(node));
  }
  for (const PoseConstraint& c : m.graph.constraints()) {
    a.constraints.push_back({owner[static_cast<std::size_t>(c.from)], owner[static_cast<std::size_t>(c.to)],
                             c.from_from_to, c.translation_sigma, c.rotation_sigma, c.huber_scale, c.kind,
                             c.weak_axis, c.weak_sigma});
  }
  return a;
}

GlobalState GlobalSlam::State() const {
  const Impl& m = *impl_;
  GlobalState s;
  s.last_node = m.previous_node;
  s.map_from_local = m.MapFromLocal();
  s.nodes.reserve(m.nodes.size());
  for (const auto& [id, n] : m.nodes) s.nodes.push_back({id, n.stamp, m.graph.pose(n.vertex)});
  for (std::size_t i = 0; i < m.submaps.size(); ++i) {
    const Impl::SubmapEntry& e = m.submaps[i];
    if (e.present) s.submaps.emplace_back(static_cast<int>(i), m.graph.pose(e.vertex));
  }
  s.trimmed_nodes = m.trimmed_nodes;
  s.stats = m.stats;
  s.stats.constraints = m.graph.num_constraints();
  return s;
}

const GlobalStats& GlobalSlam::stats() const { return impl_->stats; }

}  // namespace classmate::slam
