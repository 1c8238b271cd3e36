#pragma once
// tracks.csv beside a sequence made from a KITTI raw drive and the KITTI
// tracking benchmark's boxes (kitti-raw-0005): one annotated object a line,
//   track_id,kitti_type,first_frame,last_frame,median_speed_mps,moving,label_class
// whose points carry instance id = track_id + 1 in labels/*.label.

#include <cstdint>
#include <map>
#include <string>

namespace cndt::io {

/// Instance id -> a name such as "Van (track 0)". Throws InputError if the
/// file cannot be read, lacks the track_id or kitti_type column, or holds a
/// track id that is not an integer in 0..65534.
std::map<uint16_t, std::string> readTrackNames(const std::string& path);

}  // namespace cndt::io
