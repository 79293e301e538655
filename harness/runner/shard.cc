#include "harness/runner/shard.h"

#include <charconv>
#include <cstdlib>
#include <system_error>

namespace shadecheck {
namespace {

constexpr int kMaxShards = 1000000;  // far beyond any cluster; keeps I/N arithmetic in int

// A whole non-negative decimal number, nothing else.
std::optional<int> ParseCount(const std::string& text) {
  int value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, error] = std::from_chars(text.data(), end, value);
  if (text.empty() || error != std::errc() || ptr != end || value < 0 || value > kMaxShards) {
    return std::nullopt;
  }
  return value;
}

Result<int> ParseVariable(const std::string& name, const std::string& value) {
  if (auto n = ParseCount(value)) return *n;
  return Fail("error: " + name + "='" + value + "': not a whole number from 0 to " +
              std::to_string(kMaxShards));
}

// A Slurm job array's task as a shard index: its SLURM_ARRAY_TASK_ID counted from the array's
// first task (SLURM_ARRAY_TASK_MIN) in its steps (SLURM_ARRAY_TASK_STEP), so that `--array=1-3`
// and `--array=0-10:5` give 0, 1, 2 as `--array=0-2` does. nullopt when no array task is set.
Result<std::optional<int>> SlurmArrayIndex(const EnvLookup& env) {
  const std::optional<std::string> id = env("SLURM_ARRAY_TASK_ID");
  if (!id) return std::optional<int>();
  auto task = ParseVariable("SLURM_ARRAY_TASK_ID", *id);
  if (!task) return std::unexpected(task.error());
  int first = 0;
  if (const auto min = env("SLURM_ARRAY_TASK_MIN")) {
    auto n = ParseVariable("SLURM_ARRAY_TASK_MIN", *min);
    if (!n) return std::unexpected(n.error());
    first = *n;
  }
  int step = 1;
  if (const auto text = env("SLURM_ARRAY_TASK_STEP")) {
    auto n = ParseVariable("SLURM_ARRAY_TASK_STEP", *text);
    if (!n) return std::unexpected(n.error());
    if (*n < 1) return Fail("error: SLURM_ARRAY_TASK_STEP='" + *text + "': must be 1 or more");
    step = *n;
  }
  if (*task < first || (*task - first) % step != 0) {
    return Fail("error: SLURM_ARRAY_TASK_ID=" + *id + " is not a task of the array from " +
                std::to_string(first) + " in steps of " + std::to_string(step) +
                " (SLURM_ARRAY_TASK_MIN, SLURM_ARRAY_TASK_STEP)");
  }
  return std::optional<int>((*task - first) / step);
}

}  // namespace

std::vector<std::size_t> ShardIndices(const std::vector<CaseKey>& items, Shard shard) {
  std::vector<std::size_t> indices;
  if (shard.total <= 0 || shard.index < 0) return indices;
  for (std::size_t k = static_cast<std::size_t>(shard.index); k < items.size();
       k += static_cast<std::size_t>(shard.total)) {
    indices.push_back(k);
  }
  return indices;
}

Result<ShardFlag> ParseShardFlag(const std::string& text) {
  const auto bad = [&text](const std::string& what) {
    return Fail("error: --shard '" + text + "': " + what);
  };
  ShardFlag flag;
  const std::size_t slash = text.find('/');
  const std::string total_text = slash == std::string::npos ? text : text.substr(slash + 1);
  const auto total = ParseCount(total_text);
  if (!total || *total < 1) return bad("expected I/N or N with N a whole number from 1 up");
  flag.total = *total;
  if (slash != std::string::npos) {
    const auto index = ParseCount(text.substr(0, slash));
    if (!index) return bad("expected I/N with I a whole number from 0 up");
    if (*index >= *total) return bad("the index must be below the total (shards count from 0)");
    flag.index = *index;
  }
  return flag;
}

std::optional<std::string> ProcessEnv(const std::string& name) {
  const char* value = std::getenv(name.c_str());
  if (value == nullptr) return std::nullopt;
  return std::string(value);
}

Result<std::optional<Shard>> ResolveShard(const std::optional<std::string>& flag,
                                          const EnvLookup& env) {
  std::optional<ShardFlag> parsed;
  if (flag) {
    auto p = ParseShardFlag(*flag);
    if (!p) return std::unexpected(p.error());
    parsed = *p;
    if (parsed->index) return Shard{*parsed->index, parsed->total};
  }
  // The index: GoogleTest's, else Kubernetes', else a Slurm array task's.
  std::optional<int> index;
  std::string index_name;
  for (const char* name : {"GTEST_SHARD_INDEX", "JOB_COMPLETION_INDEX"}) {
    if (auto value = env(name)) {
      auto n = ParseVariable(name, *value);
      if (!n) return std::unexpected(n.error());
      index = *n;
      index_name = name;
      break;
    }
  }
  if (!index) {
    auto slurm = SlurmArrayIndex(env);
    if (!slurm) return std::unexpected(slurm.error());
    if (*slurm) {
      index = **slurm;
      index_name = "SLURM_ARRAY_TASK_ID";
    }
  }
  // The total: the flag's, else GoogleTest's, else ours, else the Slurm array's task count.
  std::optional<int> total;
  std::string total_name = "--shard";
  if (parsed) {
    total = parsed->total;
  } else {
    for (const char* name :
         {"GTEST_TOTAL_SHARDS", "SHADECHECK_TOTAL_SHARDS", "SLURM_ARRAY_TASK_COUNT"}) {
      if (auto value = env(name)) {
        auto n = ParseVariable(name, *value);
        if (!n) return std::unexpected(n.error());
        if (*n < 1)
          return Fail("error: " + std::string(name) + "='" + *value + "': must be 1 or more");
        total = *n;
        total_name = name;
        break;
      }
    }
  }
  if (!index && !total) return std::optional<Shard>();
  if (!index) {
    return Fail("error: " + total_name +
                " gives the number of shards but no shard index is set (--shard I/N, "
                "GTEST_SHARD_INDEX, JOB_COMPLETION_INDEX or SLURM_ARRAY_TASK_ID)");
  }
  if (!total) {
    return Fail("error: " + index_name +
                " is set but not the number of shards (--shard N, GTEST_TOTAL_SHARDS, "
                "SHADECHECK_TOTAL_SHARDS or SLURM_ARRAY_TASK_COUNT)");
  }
  if (*index >= *total) {
    return Fail("error: shard index " + std::to_string(*index) + " (" + index_name +
                ") is not below the number of shards " + std::to_string(*total) + " (" +
                total_name + ")");
  }
  return std::optional<Shard>(Shard{*index, *total});
}

std::string ShardName(Shard shard) {
  return std::to_string(shard.index) + "/" + std::to_string(shard.total);
}

}  // namespace shadecheck
