#pragma once
// The KITTI odometry / SemanticKITTI file formats: readers that validate
// every file and name it in their errors, and crash-safe writers (temporary
// file + rename) used by the simulator.
//
//   velodyne/NNNNNN.bin   float32 x y z intensity per point, sensor frame
//   labels/NNNNNN.label   uint32 per point: low 16 bits class, high 16 instance
//   poses.txt             one 3x4 row-major camera pose per frame (12 numbers)
//   calib.txt             lines "P0: 12 numbers" ... "Tr: 12 numbers"
//                         (Tr = velodyne-to-camera)
// LiDAR pose of frame k in the world: inverse(Tr) * P_k * Tr.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace cndt::io {

using KittiPoint = Eigen::Vector4f;  ///< x, y, z, intensity

/// Throws InputError if the file is missing, empty, or its size is not a
/// multiple of 16 bytes.
std::vector<KittiPoint> readKittiBin(const std::string& path);

/// Throws InputError if missing or its size is not a multiple of 4 bytes;
/// if expected_count is given (>= 0) also if the count differs from it.
std::vector<uint32_t> readKittiLabels(const std::string& path, long long expected_count = -1);

/// 4x4 homogeneous poses, one a line. Throws InputError on a line that does
/// not hold exactly 12 finite numbers (the message gives the line number).
std::vector<Eigen::Matrix4d> readKittiPoses(const std::string& path);

struct KittiCalib {
  Eigen::Matrix4d Tr = Eigen::Matrix4d::Identity();  ///< velodyne -> camera
  std::vector<Eigen::Matrix<double, 3, 4>> P;        ///< P0..P3 when present
};
/// Throws InputError when Tr is missing or any line is malformed.
KittiCalib readKittiCalib(const std::string& path);

/// inverse(Tr) * P * Tr: the camera pose P of a frame turned into the LiDAR's.
Eigen::Matrix4d lidarPoseFromCameraPose(const Eigen::Matrix4d& P, const Eigen::Matrix4d& Tr);
/// Tr * T_lidar * inverse(Tr): the inverse of lidarPoseFromCameraPose.
Eigen::Matrix4d cameraPoseFromLidarPose(const Eigen::Matrix4d& T_lidar, const Eigen::Matrix4d& Tr);

/// Crash-safe writers (cndt::writeFileAtomically); throw cndt::FileError.
void writeKittiBin(const std::string& path, const std::vector<KittiPoint>& points);
void writeKittiLabels(const std::string& path, const std::vector<uint32_t>& labels);
/// Full precision (%.9e), so that a written pose reads back to within 1e-9 relative.
void writeKittiPoses(const std::string& path, const std::vector<Eigen::Matrix4d>& poses);
void writeKittiCalib(const std::string& path, const KittiCalib& calib);

/// "000042" style frame names used by every KITTI folder.
std::string kittiFrameName(size_t index);

}  // namespace cndt::io
