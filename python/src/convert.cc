#include "convert.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>

namespace py = pybind11;

namespace centibug::python {
namespace {

template <typename T, typename Get>
py::array_t<T> PerFrame(const Trace& trace, Get get) {
  py::array_t<T> array(static_cast<py::ssize_t>(trace.frames.size()));
  auto out = array.template mutable_unchecked<1>();
  for (std::size_t i = 0; i < trace.frames.size(); ++i) {
    out(static_cast<py::ssize_t>(i)) = get(trace.frames[i]);
  }
  return array;
}

}  // namespace

py::array_t<double> PosesArray(const std::vector<Pose2>& poses) {
  py::array_t<double> array({static_cast<py::ssize_t>(poses.size()), py::ssize_t{3}});
  auto out = array.mutable_unchecked<2>();
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const auto row = static_cast<py::ssize_t>(i);
    out(row, 0) = poses[i].position.x;
    out(row, 1) = poses[i].position.y;
    out(row, 2) = poses[i].heading;
  }
  return array;
}

py::array_t<double> DoubleArray(const std::vector<double>& values) {
  py::array_t<double> array(static_cast<py::ssize_t>(values.size()));
  auto out = array.mutable_unchecked<1>();
  for (std::size_t i = 0; i < values.size(); ++i) out(static_cast<py::ssize_t>(i)) = values[i];
  return array;
}

py::dict TraceArrays(const Trace& trace) {
  const auto frames = static_cast<py::ssize_t>(trace.frames.size());
  const auto rakes = static_cast<py::ssize_t>(trace.initial_rakes.size());
  py::array_t<double> poses({frames, rakes, py::ssize_t{3}});
  auto pose_out = poses.mutable_unchecked<3>();
  py::array_t<double> scan_pose({frames, py::ssize_t{3}});
  auto scan_pose_out = scan_pose.mutable_unchecked<2>();
  std::vector<std::int64_t> scan_frames;
  std::size_t beams = 0;
  for (py::ssize_t f = 0; f < frames; ++f) {
    const Frame& frame = trace.frames[static_cast<std::size_t>(f)];
    for (py::ssize_t k = 0; k < rakes && k < static_cast<py::ssize_t>(frame.rakes.size()); ++k) {
      const Pose2& pose = frame.rakes[static_cast<std::size_t>(k)];
      pose_out(f, k, 0) = pose.position.x;
      pose_out(f, k, 1) = pose.position.y;
      pose_out(f, k, 2) = pose.heading;
    }
    scan_pose_out(f, 0) = frame.scan_pose.position.x;
    scan_pose_out(f, 1) = frame.scan_pose.position.y;
    scan_pose_out(f, 2) = frame.scan_pose.heading;
    if (!frame.scan_ranges.empty()) {
      scan_frames.push_back(f);
      beams = frame.scan_ranges.size();
    }
  }
  // Recorded scans in LaserScan layout; +inf = no return, NaN = own body, as in the C++ Scan.
  py::array_t<double> ranges({static_cast<py::ssize_t>(scan_frames.size()),
                              static_cast<py::ssize_t>(beams)});
  auto ranges_out = ranges.mutable_unchecked<2>();
  py::array_t<std::int64_t> scan_index(static_cast<py::ssize_t>(scan_frames.size()));
  auto index_out = scan_index.mutable_unchecked<1>();
  for (std::size_t s = 0; s < scan_frames.size(); ++s) {
    const auto row = static_cast<py::ssize_t>(s);
    index_out(row) = scan_frames[s];
    const std::vector<double>& scan =
        trace.frames[static_cast<std::size_t>(scan_frames[s])].scan_ranges;
    for (std::size_t b = 0; b < beams; ++b) {
      ranges_out(row, static_cast<py::ssize_t>(b)) =
          b < scan.size() ? scan[b] : std::numeric_limits<double>::quiet_NaN();
    }
  }
  py::list collisions;
  for (const CollisionEvent& event : trace.collisions) {
    py::dict item;
    item["time"] = event.time;
    item["rake"] = event.rake;
    item["obstacle_id"] = event.obstacle_id;
    item["moving"] = event.moving;
    item["kind"] = event.self ? "self" : event.moving ? "moving" : "static";
    item["other_rake"] = event.other_rake;
    collisions.append(item);
  }

  py::dict out;
  out["time"] = PerFrame<double>(trace, [](const Frame& f) { return f.time; });
  out["step"] = PerFrame<std::int64_t>(trace, [](const Frame& f) { return f.step; });
  out["rakes"] = poses;
  out["sensor_pan"] = PerFrame<double>(trace, [](const Frame& f) { return f.sensor_pan; });
  out["command_type"] = PerFrame<std::int32_t>(
      trace, [](const Frame& f) { return static_cast<std::int32_t>(f.command.type); });
  out["command_amount"] = PerFrame<double>(trace, [](const Frame& f) { return f.command.amount; });
  out["moved"] = PerFrame<double>(trace, [](const Frame& f) { return f.moved; });
  out["turned"] = PerFrame<double>(trace, [](const Frame& f) { return f.turned; });
  out["panned"] = PerFrame<double>(trace, [](const Frame& f) { return f.panned; });
  out["min_clearance"] = PerFrame<double>(trace, [](const Frame& f) { return f.min_clearance; });
  out["min_clearance_moving"] =
      PerFrame<double>(trace, [](const Frame& f) { return f.min_clearance_moving; });
  out["collisions"] = PerFrame<std::int32_t>(trace, [](const Frame& f) { return f.collisions; });
  out["scan_pose"] = scan_pose;
  out["scan_frames"] = scan_index;
  out["ranges"] = ranges;
  out["initial_rakes"] = PosesArray(trace.initial_rakes);
  out["collision_events"] = collisions;
  // Odometry drift only (docs/noise.md): the head pose the planner believed after each step.
  const bool drift = std::any_of(trace.frames.begin(), trace.frames.end(), [](const Frame& f) {
    return f.believed_head.has_value();
  });
  if (drift) {
    py::array_t<double> believed({frames, py::ssize_t{3}});
    auto believed_out = believed.mutable_unchecked<2>();
    for (py::ssize_t f = 0; f < frames; ++f) {
      const Pose2 pose =
          trace.frames[static_cast<std::size_t>(f)].believed_head.value_or(Pose2{});
      believed_out(f, 0) = pose.position.x;
      believed_out(f, 1) = pose.position.y;
      believed_out(f, 2) = pose.heading;
    }
    out["believed_head"] = believed;
  }
  return out;
}

}  // namespace centibug::python
