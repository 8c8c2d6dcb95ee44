// Everything `centibug run` writes: result.json, trace.csv, snapshots.svg, player.html.
// All are pure functions of (scenario, world, trace, metrics).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "centibug/metrics.h"
#include "centibug/scenario.h"
#include "centibug/simulator.h"
#include "centibug/world.h"

namespace centibug {

std::string ResultJson(const ScenarioDef& scenario, const Metrics& metrics);
/// One row per step: step, time, command, per-rake x, y, heading, clearance, collisions.
/// `stride` N > 1 thins it to the frames of steps N, 2N, ... and the last frame; each row's
/// moved_m, turned_rad and collisions are then sums, and min_clearance_m the minimum, over
/// the steps since the previous row (stride 1 = one row per step, the same numbers).
/// Throws std::invalid_argument for stride 0.
std::string TraceCsv(const Trace& trace, std::size_t stride = 1);
/// The paper's Figure 12 style: a grid of `panels` snapshots of one run. Static obstacles
/// green, moving grey (with their id and a velocity arrow), start yellow, goal red, the
/// travelled path black, every rake drawn with its virtual circle. Each panel has a scale
/// bar and, when the robot is small in the panel, a magnified inset around it; a legend
/// under the panels names every symbol.
std::string SnapshotsSvg(const ScenarioDef& scenario, const World& world, const Trace& trace,
                         int panels = 12);
/// One self-contained HTML file (no network): play, pause, scrub, zoom, follow the robot, an
/// inset (magnified robot or overview); overlays for open points, sub-goals, the critical
/// point, d_min and virtual circles; obstacle ids, velocity arrows and trails. The page
/// honours "#t=SECONDS" (and more, see docs/outputs.md) and exposes window.centibugPlayer.
std::string PlayerHtml(const ScenarioDef& scenario, const World& world, const Trace& trace,
                       const Metrics& metrics);

/// One planner's run in a comparison (Figure 1 of the paper: several bug algorithms' paths
/// overlaid in one scene).
struct ComparedRun {
  std::string label;  ///< the planner's name, shown in the legend
  const Trace* trace = nullptr;
  Metrics metrics;
};
/// Every run's head path overlaid on the scene, each in its own colour, with a legend giving
/// outcome, path length, TC and collisions. Paths that coincide are drawn as nested strokes
/// (wider first) and the legend says which runs share a path. `reference` (may be empty) is drawn
/// dashed as the optimal path of length `reference_length_m`; ratios in the legend are to that
/// length.
std::string CompareSvg(const ScenarioDef& scenario, const World& world,
                       const std::vector<ComparedRun>& runs, const std::vector<Vec2>& reference,
                       double reference_length_m);

/// Writes `content` to `path` under the temporary name `path`.tmp and renames it, so the file
/// is either whole or absent (the temporary is removed on failure). The folder must exist.
/// Throws std::runtime_error naming the file.
void WriteFileAtomically(const std::string& path, const std::string& content);

/// Choices for WriteRunOutputs; the defaults give the full outputs.
struct OutputOptions {
  /// trace.csv keeps every `trace_stride`-th step and the last (see TraceCsv); >= 1.
  std::size_t trace_stride = 1;
};

/// Writes the four files into `out_dir` (created if needed). Each file is written to a
/// temporary name and renamed, so nothing is left half-written. Throws std::runtime_error
/// (std::invalid_argument for a trace_stride of 0, before anything is written).
void WriteRunOutputs(const std::string& out_dir, const ScenarioDef& scenario, const World& world,
                     const Trace& trace, const Metrics& metrics, const OutputOptions& options = {});

}  // namespace centibug
