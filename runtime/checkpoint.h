#pragma once
// Checkpoint files (DESIGN.md section 7): one versioned binary file per run directory,
// DIR/checkpoint.bin, written to DIR/checkpoint.bin.tmp and renamed, so a crash never leaves a half
// checkpoint. Layout: the magic "ICEBOND-CKPT\n", the format version, the IceBond version, the scene
// name, the OpenMP thread count of the run, the payload length, its FNV-1a hash, then the payload
// (the scene's state, see SteppedScene). Reading checks every one of these and throws
// CheckpointError with a message that says what is wrong; it never crashes on a damaged file.
#include <cstdint>
#include <filesystem>
#include <string>

#include "common/state_stream.h"

namespace icebond::scenes {

inline constexpr std::uint32_t kCheckpointFormatVersion = 3;  // 2: bond rows without sigma, tau, mode; 3: the hash covers the header

struct CheckpointHeader {
  std::uint32_t formatVersion = kCheckpointFormatVersion;
  std::string icebondVersion;  // ICEBOND_VERSION of the writer
  std::string scene;           // scene name
  std::int32_t threads = 0;    // OpenMP threads the run used (results are bitwise per thread count)
};

// Writes header + payload atomically (temporary file, then rename) [throws std::runtime_error].
void writeCheckpoint(const std::filesystem::path& file, const CheckpointHeader& header, const std::string& payload);
// Reads and checks only the header (magic, format and IceBond versions, scene, threads), from the
// file's first bytes [throws CheckpointError].
CheckpointHeader readCheckpointHeader(const std::filesystem::path& file);
// Reads and checks a checkpoint; returns the payload [throws CheckpointError].
std::string readCheckpoint(const std::filesystem::path& file, CheckpointHeader& header);

}  // namespace icebond::scenes
