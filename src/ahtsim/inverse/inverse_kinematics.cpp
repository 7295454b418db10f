#include "ahtsim/inverse/inverse_kinematics.h"

#include <fmt/format.h>

#include <cmath>
#include <algorithm>
#include <memory>

#include <Simbody.h>

#include "ahtsim/engine/simbody/simbody_system.h"
#include "ahtsim/error.h"
#include "ahtsim/motion/base_motion.h"
#include "ahtsim/inverse/model_coordinates.h"

namespace ahtsim::inverse {
namespace {
using namespace SimTK;

std::vector<size_t> frames_in_range(const MarkerTrajectories& m, const IkProblem& p) {
  std::vector<size_t> out;
  const double eps = 1e-9;
  for (size_t f = 0; f < m.frames(); ++f)
    if (!p.time_range_s || (m.time_s[f] >= (*p.time_range_s)[0] - eps && m.time_s[f] <= (*p.time_range_s)[1] + eps))
      out.push_back(f);
  if (out.empty()) throw Error("inverse kinematics: no marker frame lies in the time range");
  return out;
}

struct TrackedMarker {
  std::string name;
  int data_index;
  Markers::MarkerIx ix;
};

class Tracker {
 public:
  Tracker(const Model& model, const MarkerTrajectories& data, const IkProblem& p, double first_time_s)
      : model_(model), data_(data), sys_(model, base_), coords_(model_coordinates(model)) {
    state_ = sys_.make_state(model, first_time_s);
    sys_.system.realize(state_, Stage::Time);
    sys_.system.prescribe(state_);
    assembler_ = std::make_unique<Assembler>(sys_.system);
    assembler_->setAccuracy(p.accuracy);
    if (p.constraint_weight < 1e300) assembler_->setSystemConstraintsWeight(p.constraint_weight);
    assembler_->lockMobilizer(sys_.mobods[model.base_index].getMobilizedBodyIndex());
    add_markers(p);
    add_coordinate_goals(p);
    assembler_->initialize(state_);
  }

  IkFrameError solve(size_t frame, bool first) {
    const double t = data_.time_s[frame];
    for (size_t k = 0; k < tracked_.size(); ++k) {
      const auto& x = data_.positions_m[frame][tracked_[k].data_index];
      markers_->moveOneObservation(Markers::ObservationIx(static_cast<int>(k)), SimTK::Vec3(x[0], x[1], x[2]));
    }
    for (size_t k = 0; k < goals_.size(); ++k) goals_[k]->setValue(goal_values_[k](t));
    try {
      if (first) assembler_->assemble(); else assembler_->track(t);
    } catch (const std::exception& e) {
      throw Error(fmt::format("inverse kinematics: the assembler failed at frame {} (t = {} s): {}",
                              data_.frame_numbers.empty() ? frame + 1 : data_.frame_numbers[frame], t, e.what()));
    }
    assembler_->updateFromInternalState(state_);
    return errors(frame);
  }

  std::vector<double> values() const {
    std::vector<double> out;
    for (const auto& c : coords_) out.push_back(coordinate_value(sys_, state_, c));
    return out;
  }
  const std::vector<CoordinateSlot>& coordinates() const { return coords_; }
  std::vector<std::string> marker_names() const {
    std::vector<std::string> out;
    for (const auto& m : tracked_) out.push_back(m.name);
    return out;
  }

 private:
  void add_markers(const IkProblem& p) {
    auto markers = std::make_unique<Markers>();
    for (const auto& mk : model_.markers) {
      const auto w = p.marker_weights.find(mk.name);
      const int d = data_.find(mk.name);
      if (w == p.marker_weights.end() || !(w->second > 0) || d < 0) continue;
      const auto& pos = mk.position_m;
      const auto ix = markers->addMarker(mk.name, sys_.mobods[mk.body_index].getMobilizedBodyIndex(),
                                         SimTK::Vec3(pos[0], pos[1], pos[2]), w->second);
      tracked_.push_back({mk.name, d, ix});
    }
    for (const auto& task : p.marker_weights) {
      const std::string& name = task.first;  // a named copy: lambdas capture no structured bindings in C++17
      if (task.second > 0 && model_.markers.end() == std::find_if(model_.markers.begin(), model_.markers.end(),
                                                                  [&](const Marker& m) { return m.name == name; }))
        throw Error(fmt::format("inverse kinematics: marker task '{}' names no marker of model '{}'", name, model_.name));
    }
    if (tracked_.empty())
      throw Error(fmt::format("inverse kinematics: no weighted model marker of '{}' has a trajectory in the data",
                              model_.name));
    Array_<Markers::MarkerIx> order;
    for (const auto& m : tracked_) order.push_back(m.ix);
    markers->defineObservationOrder(order);
    markers_ = markers.get();
    assembler_->adoptAssemblyGoal(markers.release());
  }

  void add_coordinate_goals(const IkProblem& p) {
    // OpenSim's AssemblySolver: a clamped coordinate stays within its range; a locked one is
    // held by its constraint (the system's PrescribedMotion, enforced with the constraints).
    for (const auto& c : coords_)
      if (c.coordinate->clamped && !c.coordinate->locked)
        assembler_->restrictQ(sys_.joint_mobods[c.joint].getMobilizedBodyIndex(), MobilizerQIndex(c.index),
                              c.coordinate->range_min, c.coordinate->range_max);
    for (const auto& g : p.coordinate_goals) {
      const auto it = std::find_if(coords_.begin(), coords_.end(), [&](const CoordinateSlot& c) { return c.name == g.coordinate; });
      if (it == coords_.end())
        throw Error(fmt::format("inverse kinematics: coordinate task '{}' names no coordinate of model '{}'", g.coordinate,
                                model_.name));
      if (!(g.weight > 0)) continue;
      auto q = std::make_unique<QValue>(sys_.joint_mobods[it->joint].getMobilizedBodyIndex(), MobilizerQIndex(it->index),
                                        g.value(0.0));
      goals_.push_back(q.get());
      goal_values_.push_back(g.value);
      assembler_->adoptAssemblyGoal(q.release(), g.weight);
    }
  }

  IkFrameError errors(size_t frame) const {
    IkFrameError e;
    e.time_s = data_.time_s[frame];
    for (const auto& m : tracked_) {
      const auto& x = data_.positions_m[frame][m.data_index];
      if (!std::isfinite(x[0])) continue;
      const double d = (markers_->findCurrentMarkerLocation(m.ix) - SimTK::Vec3(x[0], x[1], x[2])).norm();
      e.total_squared_m2 += d * d;
      ++e.markers;
      if (d >= e.max_m) e.max_m = d, e.max_marker = m.name;
    }
    e.rms_m = e.markers ? std::sqrt(e.total_squared_m2 / static_cast<double>(e.markers)) : 0.0;
    return e;
  }

  const Model& model_;
  const MarkerTrajectories& data_;
  FixedBaseMotion base_;
  SimbodySystem sys_;
  std::vector<CoordinateSlot> coords_;
  State state_;
  std::unique_ptr<Assembler> assembler_;
  Markers* markers_ = nullptr;  // owned by the assembler
  std::vector<TrackedMarker> tracked_;
  std::vector<QValue*> goals_;  // owned by the assembler
  std::vector<std::function<double(double)>> goal_values_;
};

}  // namespace

IkSolution solve_inverse_kinematics(const Model& model, const MarkerTrajectories& data, const IkProblem& p,
                                    const std::function<void(size_t, size_t)>& progress) {
  const std::vector<size_t> frames = frames_in_range(data, p);
  Tracker tracker(model, data, p, data.time_s[frames.front()]);
  IkSolution out;
  out.markers_used = tracker.marker_names();
  for (const auto& c : tracker.coordinates())
    out.coordinates.columns.push_back({c.name, c.rotational ? "rad" : "m", {}});
  for (size_t k = 0; k < frames.size(); ++k) {
    out.errors.push_back(tracker.solve(frames[k], k == 0));
    out.coordinates.time_s.push_back(data.time_s[frames[k]]);
    const auto q = tracker.values();
    for (size_t i = 0; i < q.size(); ++i) out.coordinates.columns[i].values.push_back(q[i]);
    if (progress) progress(k + 1, frames.size());
  }
  return out;
}

}  // namespace ahtsim::inverse
