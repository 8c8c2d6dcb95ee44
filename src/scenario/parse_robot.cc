// `robot:` (the chain of rakes) and `sensor:` (the head's range sensor) sections.
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "centibug/errors.h"
#include "centibug/range_sensor.h"
#include "scenario/parse.h"
#include "scenario/ranges.h"

namespace centibug::scenario_internal {
namespace {

RakeDef ParseRake(const Field& rake) {
  rake.ExpectKeys({"front", "rear", "half_track", "width", "lambda"});
  RakeDef def;
  def.front = NumberOr(rake, "front", def.front, PositiveUpTo(kMaxRobotPart));
  def.rear = NumberOr(rake, "rear", def.rear, PositiveUpTo(kMaxRobotPart));
  def.half_track = NumberOr(rake, "half_track", def.half_track, PositiveUpTo(kMaxRobotPart));
  def.width = NumberOr(rake, "width", def.width, PositiveUpTo(kMaxRobotPart));
  def.lambda = NumberOr(rake, "lambda", def.lambda, Between(1.0, true, kMaxLambda, true));
  if (def.width < 2.0 * def.half_track) {
    // Report at whichever of the two the file gives (width first).
    const std::optional<Field> width = rake.Optional("width");
    const Field& at = width ? *width : *rake.Optional("half_track");
    at.Fail("width must be >= 2 * half_track (the wheels lie inside the body), got width " +
            FormatNumber(def.width) + " and half_track " + FormatNumber(def.half_track));
  }
  return def;
}

// The joint limit must be one the chain's bodies allow (docs/robot.md "Rigid hitch").
void CheckBodyFits(const Field& robot, const ChainDef& def) {
  if (def.rakes < 2) return;
  const std::optional<Field> hitch = robot.Optional("hitch_spacing");
  const std::optional<Field> rake = robot.Optional("rake");
  const double length = RakeLength(def.rake);
  if (!(def.hitch_spacing > length)) {
    const Field& at = hitch ? *hitch : rake ? *rake : robot;
    at.Fail("hitch_spacing must be > the rake's front + rear (neighbouring rakes would overlap "
            "with the chain straight), got hitch_spacing " + FormatNumber(def.hitch_spacing) +
            " and front + rear " + FormatNumber(length));
  }
  const double usable = LargestUsableJointAngle(def);
  if (def.max_joint_angle > usable + 1e-12) {
    const std::optional<Field> joint = robot.Optional("max_joint_angle_deg");
    const Field& at = joint ? *joint : hitch ? *hitch : rake ? *rake : robot;
    at.Fail("max_joint_angle_deg " + FormatNumber(RadToDeg(def.max_joint_angle)) +
            " is more than this chain's rakes allow: beyond " + FormatNumber(RadToDeg(usable)) +
            " degrees two rakes of " + FormatNumber(length) + " x " +
            FormatNumber(def.rake.width) + " m at a hitch spacing of " +
            FormatNumber(def.hitch_spacing) + " m overlap");
  }
}

OdometryNoiseDef ParseOdometry(const Field& odometry) {
  odometry.ExpectKeys({"per_metre", "per_radian"});
  OdometryNoiseDef def;
  def.per_metre = NumberOr(odometry, "per_metre", def.per_metre, NonNegativeUpTo(kMaxFraction));
  def.per_radian =
      NumberOr(odometry, "per_radian", def.per_radian, NonNegativeUpTo(kMaxFraction));
  return def;
}

}  // namespace

ChainDef ParseRobot(const Field& robot) {
  robot.ExpectKeys({"rakes", "rake", "hitch_spacing", "speed", "turn_rate_deg",
                    "max_joint_angle_deg", "odometry", "kinematics"});
  ChainDef def;
  if (const std::optional<Field> rakes = robot.Optional("rakes")) {
    def.rakes = static_cast<int>(rakes->Integer(1, kMaxRakes));
  }
  if (const std::optional<Field> rake = robot.Optional("rake")) def.rake = ParseRake(*rake);
  def.hitch_spacing =
      NumberOr(robot, "hitch_spacing", def.hitch_spacing, PositiveUpTo(kMaxRobotPart));
  def.speed = NumberOr(robot, "speed", def.speed, PositiveUpTo(kMaxSpeed));
  def.turn_rate = DegreesOr(robot, "turn_rate_deg", def.turn_rate, PositiveUpTo(kMaxTurnRateDeg));
  def.max_joint_angle =
      DegreesOr(robot, "max_joint_angle_deg", def.max_joint_angle, Between(0, false, 90, true));
  CheckBodyFits(robot, def);
  if (const std::optional<Field> kinematics = robot.Optional("kinematics")) {
    const std::string name = kinematics->String();
    if (name == "trailer") {
      def.kinematics = Kinematics::kTrailer;
    } else if (name != "follow_the_leader") {
      kinematics->Fail("unknown kinematics '" + ClipValue(name) +
                       "' (expected one of: follow_the_leader, trailer)");
    }
  }
  if (const std::optional<Field> odometry = robot.Optional("odometry")) {
    def.odometry = ParseOdometry(*odometry);
  }
  return def;
}

RangeSensorDef ParseSensor(const Field& sensor) {
  sensor.ExpectKeys({"fov_deg", "angle_increment_deg", "range_min", "range_max", "noise_stddev",
                     "dropout", "spurious", "pan_limit_deg", "self_filter"});
  RangeSensorDef def;
  def.fov = DegreesOr(sensor, "fov_deg", def.fov, Between(0, false, 360, true));
  def.angle_increment = DegreesOr(sensor, "angle_increment_deg", def.angle_increment, Positive());
  if (def.angle_increment > def.fov + kGeomEps) {
    const std::optional<Field> increment = sensor.Optional("angle_increment_deg");
    const Field& at = increment ? *increment : *sensor.Optional("fov_deg");
    at.Fail("angle_increment_deg must be <= fov_deg");
  }
  if (std::round(def.fov / def.angle_increment) + 1.0 > kMaxBeamsPerScan) {
    const std::optional<Field> increment = sensor.Optional("angle_increment_deg");
    const Field& at = increment ? *increment : *sensor.Optional("fov_deg");
    at.Fail("fov_deg / angle_increment_deg gives " +
            FormatNumber(std::round(def.fov / def.angle_increment) + 1.0) +
            " beams per scan, more than the " + FormatNumber(kMaxBeamsPerScan) + " allowed");
  }
  def.range_min = NumberOr(sensor, "range_min", def.range_min, NonNegativeUpTo(kMaxSensorRange));
  def.range_max = NumberOr(sensor, "range_max", def.range_max, PositiveUpTo(kMaxSensorRange));
  if (!(def.range_min < def.range_max)) {
    const std::optional<Field> range_min = sensor.Optional("range_min");
    const Field& at = range_min ? *range_min : *sensor.Optional("range_max");
    at.Fail("range_min must be < range_max");
  }
  def.noise_stddev = NumberOr(sensor, "noise_stddev", def.noise_stddev, NonNegativeUpTo(kMaxNoise));
  def.dropout = NumberOr(sensor, "dropout", def.dropout, NonNegativeUpTo(kMaxFraction));
  def.spurious = NumberOr(sensor, "spurious", def.spurious, NonNegativeUpTo(kMaxFraction));
  // One draw decides each beam: dropped, spurious or true, so the two fractions share one.
  if (def.dropout + def.spurious > 1.0) {
    sensor.Optional("spurious")->Fail("dropout + spurious must be <= 1, got " +
                                      FormatNumber(def.dropout) + " + " +
                                      FormatNumber(def.spurious));
  }
  def.pan_limit = DegreesOr(sensor, "pan_limit_deg", def.pan_limit, Between(0, true, 180, true));
  // Bool() fails naming file, line and field for anything but true/false.
  if (const std::optional<Field> self_filter = sensor.Optional("self_filter")) {
    def.self_filter = self_filter->Bool();
  }
  return def;
}

}  // namespace centibug::scenario_internal
