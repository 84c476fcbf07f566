#pragma once
// Reading a whole input file with a size cap, so that /dev/zero or a runaway file is an error
// instead of gigabytes of memory.

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace ringtoss {

// Caps for the files the shell reads (bytes).
inline constexpr std::size_t kMaxSceneFileBytes = 16u << 20;       // scene YAML, URDF
inline constexpr std::size_t kMaxTrajectoryFileBytes = 64u << 20;   // trajectory CSV (an export of 60 s is ~8 MiB)

// The file's bytes. Throws InputError(path, "cannot open WHAT: REASON"), "... is a directory",
// or "WHAT is larger than N MiB" without reading more than max_bytes + 1 bytes.
std::string ReadFileText(const std::filesystem::path& path, std::size_t max_bytes, std::string_view what);

}  // namespace ringtoss
