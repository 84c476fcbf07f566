#pragma once
// Writing a whole file so that a crash, a kill or a failed write never leaves it half written:
// the text goes to a temporary file beside the target, is flushed to disk (fsync), and is renamed
// over the target. On any failure the temporary file is removed and the old file stays as it was.

#include <filesystem>
#include <string_view>

namespace ringtoss {

// Throws InputError(path, "cannot write WHAT: REASON") on failure (REASON from errno).
void WriteFileAtomically(const std::filesystem::path& path, std::string_view text, std::string_view what);

}  // namespace ringtoss
