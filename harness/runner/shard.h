// Sharding: which slice of a run's (submission, case) pairs one of N processes runs, and where
// I and N come from (--shard, GoogleTest's and Kubernetes' environment variables).
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/result.h"
#include "harness/results/case_result.h"

namespace shadecheck {

/// One of `total` slices of a run; `index` in [0, total).
struct Shard {
  int index = 0;
  int total = 1;

  bool operator==(const Shard&) const = default;
};

/// Positions in `items` (the run's order) that `shard` runs: every total-th from `index` on, so
/// slices interleave and item k always lands in shard k mod total.
std::vector<std::size_t> ShardIndices(const std::vector<CaseKey>& items, Shard shard);

/// Parses `--shard` text: "I/N" (both given) or "N" (the index comes from the environment).
struct ShardFlag {
  std::optional<int> index;
  int total = 1;
};
/// Parses the value of `--shard`; the error names the flag and what is wrong.
Result<ShardFlag> ParseShardFlag(const std::string& text);

/// The environment a shard is chosen from: returns a variable's value, or nullopt when unset.
using EnvLookup = std::function<std::optional<std::string>(const std::string& name)>;

/// The process's own environment (getenv): an EnvLookup for ResolveShard.
std::optional<std::string> ProcessEnv(const std::string& name);

/// The shard to run, by the precedence in docs/scaling.md: `--shard I/N` alone; else the index
/// from GTEST_SHARD_INDEX, else JOB_COMPLETION_INDEX, else SLURM_ARRAY_TASK_ID (counted from
/// SLURM_ARRAY_TASK_MIN in SLURM_ARRAY_TASK_STEP steps), and the total from `--shard N`, else
/// GTEST_TOTAL_SHARDS, else SHADECHECK_TOTAL_SHARDS, else SLURM_ARRAY_TASK_COUNT; nullopt when
/// nothing asks for sharding.
Result<std::optional<Shard>> ResolveShard(const std::optional<std::string>& flag,
                                          const EnvLookup& env);

/// "I/N" as `--shard` takes it.
std::string ShardName(Shard shard);

}  // namespace shadecheck
