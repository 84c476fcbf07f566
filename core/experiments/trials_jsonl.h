#pragma once
// Trials as data: a JSON Lines file of one run, its first line the run (what every shard of it
// shares), then one object per finished trial in the order they finished. Written a line at a
// time with one write(2) and an fsync, so a kill leaves at most a torn last line, which reading
// drops (and resuming cuts off). Numbers are written so that they read back as the same doubles:
// merging shards gives the same figures, to the bit, as one process running them all.

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/experiments/trials.h"

namespace ringtoss {

inline constexpr int kTrialsFileFormat = 1;
// Seeds are written as JSON numbers: at most 2^53, which every JSON reader holds exactly.
inline constexpr std::uint64_t kMaxTrialSeed = 9007199254740992ULL;

// What identifies a run: its shards and a resumed run must agree on all of it.
struct TrialsRun {
  std::size_t count = 0;
  std::uint64_t seed = kDefaultTrialSeed;
  TrialBand band;
  bool ideal_grasp = false;
  std::string game;    // GameName
  std::string scene;   // the scene file, as loaded (for people: runs compare its bytes' hash)
  // A hash of everything else a trial's outcome depends on (TrialsSetupFingerprint).
  std::string setup_fingerprint;
  PerturbSpec perturb;  // written only when not empty (a run without it reads as before)
};
bool operator==(const TrialsRun& a, const TrialsRun& b);

// FNV-1a (64 bit, hex) of the scene file's bytes, the scene's poses and settings as now, and the
// setup (physics settings, friction overrides, gripper force, the plan options the shell sets).
// A guard against merging or resuming a different run, not a proof that two runs are the same.
std::string TrialsSetupFingerprint(const Scene& scene, const TossTrialSetup& setup);

// One line each (no newline).
std::string TrialsRunJson(const TrialsRun& run);
// `members`, when given, go after the trial's number (", \"key\": value" each): a sweep's value.
std::string TrialJson(std::size_t index, const TrialRecord& record, const Eigen::Vector3d& p_WTarget,
                      const std::string& members = "");

struct TrialsFile {
  std::filesystem::path path;
  TrialsRun run;
  std::map<std::size_t, TrialRecord> trials;  // 0-based index -> the trial (done)
  std::uintmax_t complete_bytes = 0;          // the file up to its last whole line
  bool torn_tail = false;                     // it ended in a line without its newline (dropped)
};
// Throws InputError "PATH:LINE: ..." for a line that is not a trial of the run, or a trial twice.
TrialsFile ReadTrialsFile(const std::filesystem::path& path);

// The run the files' trials make together, as RunTrials would have returned it (the trials none
// of them has are not done). Throws InputError naming the files when their runs differ, or one
// trial appears in two files with different results.
TrialsResult MergeTrialsFiles(const std::vector<TrialsFile>& files);

// Appends trial lines to a file, creating it with its run line, or (resume) after the whole lines
// of one that holds the same run. Each line: one write(2), then fsync.
class TrialsFileAppender {
 public:
  // Throws InputError(path, ...) when it cannot be opened, or (resume) holds another run.
  TrialsFileAppender(const std::filesystem::path& path, const TrialsRun& run, const TrialsFile* resume_from);
  ~TrialsFileAppender();
  TrialsFileAppender(const TrialsFileAppender&) = delete;
  TrialsFileAppender& operator=(const TrialsFileAppender&) = delete;

  void Append(const std::string& line);  // throws InputError with the reason when the write fails

 private:
  std::filesystem::path path_;
  int fd_ = -1;
};

}  // namespace ringtoss
