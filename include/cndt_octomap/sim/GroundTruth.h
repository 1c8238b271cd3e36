#pragma once
// Ground truth of a simulated sequence: which objects exist, how they move,
// and what changed since earlier traversals of the same scenario. Written
// beside the scans as two CSV files with a header line:
//
// objects.csv: instance,class_id,class_name,motion,status,first_scan,last_scan,length,width,height
//   one row per thing (vehicle, person, cyclist; not road or buildings) that
//   is present in this traversal or was present in an earlier one.
//   motion  static | moving
//   status  static   parked, present here and in every earlier traversal
//           moving   moves during this traversal (exists in this one only)
//           left     present in an earlier traversal, absent here (first_scan = last_scan = -1)
//           arrived  present here, absent from some earlier traversal
//           In the first traversal every parked thing is static.
//   first_scan, last_scan  first and last scan index at which it exists
//   length, width, height  box size along its x, y, z (m)
//
// boxes.csv: scan,instance,cx,cy,cz,length,width,height,yaw
//   one row per scan per thing present then: the box centre in the world
//   frame (m) and heading about z (rad). Things that left have one row with
//   scan = -1: the box they occupied when last present, so an evaluation can
//   count what a map still holds there.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace cndt::sim {

struct Scenario;

enum class ObjectMotion { Static, Moving };
enum class ObjectStatus { Static, Moving, Left, Arrived };

const char* motionName(ObjectMotion motion);
const char* statusName(ObjectStatus status);

struct ObjectRecord {
  uint16_t instance = 0;
  uint16_t class_id = 0;
  std::string class_name;
  ObjectMotion motion = ObjectMotion::Static;
  ObjectStatus status = ObjectStatus::Static;
  long first_scan = -1, last_scan = -1;
  double length = 0.0, width = 0.0, height = 0.0;  ///< m
};

struct BoxRecord {
  long scan = -1;  ///< -1: former box of a thing that left
  uint16_t instance = 0;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< m, world frame
  double length = 0.0, width = 0.0, height = 0.0;    ///< m
  double yaw = 0.0;                                  ///< rad

  /// True when the world point lies inside the box grown by margin_m.
  bool contains(const Eigen::Vector3d& p, double margin_m = 0.0) const;
};

struct GroundTruth {
  std::vector<ObjectRecord> objects;  ///< sorted by instance
  std::vector<BoxRecord> boxes;       ///< sorted by scan, then instance (scan -1 first)

  const ObjectRecord* findObject(uint16_t instance) const;
};

/// Ground truth of one traversal, computed from the scenario.
GroundTruth groundTruth(const Scenario& scenario, size_t traversal);

/// Writes sequence_dir/objects.csv and boxes.csv (crash-safe). Throws cndt::FileError.
void writeGroundTruth(const GroundTruth& truth, const std::string& sequence_dir);
/// Reads them back. Throws cndt::InputError naming the file and line.
GroundTruth readGroundTruth(const std::string& sequence_dir);

}  // namespace cndt::sim
