// C++ values as numpy arrays and Python dicts (copies: Python owns what it gets).
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <vector>

#include "centibug/geometry.h"
#include "centibug/simulator.h"

namespace centibug::python {

/// (N, 3) array of [x, y, heading] rows.
pybind11::array_t<double> PosesArray(const std::vector<Pose2>& poses);
/// (N,) array.
pybind11::array_t<double> DoubleArray(const std::vector<double>& values);
/// The trace as arrays, one row per frame (see python/README.md, "The trace"):
/// time, step, rakes (F, K, 3), sensor_pan, command_type, command_amount, moved, turned,
/// panned, min_clearance, min_clearance_moving, collisions, scan_pose (F, 3); the recorded
/// scans as scan_frames (S,) and ranges (S, B); initial_rakes (K, 3); collision events.
pybind11::dict TraceArrays(const Trace& trace);

}  // namespace centibug::python
