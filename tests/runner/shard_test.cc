#include "harness/runner/shard.h"

#include <map>

#include <gtest/gtest.h>

namespace shadecheck {
namespace {

std::vector<CaseKey> Items(int n) {
  std::vector<CaseKey> items;
  for (int i = 0; i < n; ++i) items.push_back(CaseKey{"", "case" + std::to_string(i)});
  return items;
}

EnvLookup Env(std::map<std::string, std::string> vars) {
  return [vars](const std::string& name) -> std::optional<std::string> {
    auto it = vars.find(name);
    if (it == vars.end()) return std::nullopt;
    return it->second;
  };
}

TEST(ShardIndicesTest, InterleavesFromTheIndex) {
  EXPECT_EQ(ShardIndices(Items(7), Shard{1, 3}), (std::vector<std::size_t>{1, 4}));
  EXPECT_EQ(ShardIndices(Items(7), Shard{0, 3}), (std::vector<std::size_t>{0, 3, 6}));
}

TEST(ShardIndicesTest, ShardsCoverEveryItemOnce) {
  std::vector<int> seen(10, 0);
  for (int index = 0; index < 4; ++index) {
    for (std::size_t k : ShardIndices(Items(10), Shard{index, 4})) ++seen[k];
  }
  EXPECT_EQ(seen, std::vector<int>(10, 1));
}

TEST(ShardIndicesTest, MoreShardsThanItemsLeavesSomeEmpty) {
  EXPECT_TRUE(ShardIndices(Items(2), Shard{3, 5}).empty());
}

TEST(ResolveShardTest, NothingAsked) {
  const auto shard = ResolveShard(std::nullopt, Env({}));
  ASSERT_TRUE(shard);
  EXPECT_FALSE(shard->has_value());
}

TEST(ResolveShardTest, FlagWinsOverEnvironment) {
  const auto shard =
      ResolveShard("2/5", Env({{"GTEST_SHARD_INDEX", "0"}, {"GTEST_TOTAL_SHARDS", "2"}}));
  ASSERT_TRUE(shard);
  EXPECT_EQ(**shard, (Shard{2, 5}));
}

TEST(ResolveShardTest, GoogleTestVariables) {
  const auto shard =
      ResolveShard(std::nullopt, Env({{"GTEST_SHARD_INDEX", "1"}, {"GTEST_TOTAL_SHARDS", "3"}}));
  ASSERT_TRUE(shard);
  EXPECT_EQ(**shard, (Shard{1, 3}));
}

TEST(ResolveShardTest, KubernetesIndexWithTotalFromFlag) {
  const auto shard = ResolveShard("4", Env({{"JOB_COMPLETION_INDEX", "3"}}));
  ASSERT_TRUE(shard);
  EXPECT_EQ(**shard, (Shard{3, 4}));
}

TEST(ResolveShardTest, KubernetesIndexWithTotalFromVariable) {
  const auto shard = ResolveShard(
      std::nullopt, Env({{"JOB_COMPLETION_INDEX", "0"}, {"SHADECHECK_TOTAL_SHARDS", "2"}}));
  ASSERT_TRUE(shard);
  EXPECT_EQ(**shard, (Shard{0, 2}));
}

TEST(ResolveShardTest, GoogleTestIndexBeforeKubernetes) {
  const auto shard =
      ResolveShard("3", Env({{"GTEST_SHARD_INDEX", "1"}, {"JOB_COMPLETION_INDEX", "2"}}));
  ASSERT_TRUE(shard);
  EXPECT_EQ(**shard, (Shard{1, 3}));
}

// `sbatch --array=0-2`: each task's id is its shard, the array's task count the total.
TEST(ResolveShardTest, SlurmArrayTaskAndCount) {
  const auto shard = ResolveShard(
      std::nullopt, Env({{"SLURM_ARRAY_TASK_ID", "2"}, {"SLURM_ARRAY_TASK_COUNT", "3"}}));
  ASSERT_TRUE(shard) << shard.error().message;
  EXPECT_EQ(*shard, (Shard{2, 3}));
}

// `--array=1-3` and `--array=10-20:5` name their tasks 0, 1, 2 as `--array=0-2` does.
TEST(ResolveShardTest, SlurmArrayTasksCountFromTheFirstInSteps) {
  const auto from_one = ResolveShard(std::nullopt, Env({{"SLURM_ARRAY_TASK_ID", "1"},
                                                        {"SLURM_ARRAY_TASK_MIN", "1"},
                                                        {"SLURM_ARRAY_TASK_COUNT", "3"}}));
  ASSERT_TRUE(from_one) << from_one.error().message;
  EXPECT_EQ(*from_one, (Shard{0, 3}));
  const auto stepped = ResolveShard(std::nullopt, Env({{"SLURM_ARRAY_TASK_ID", "20"},
                                                       {"SLURM_ARRAY_TASK_MIN", "10"},
                                                       {"SLURM_ARRAY_TASK_STEP", "5"},
                                                       {"SLURM_ARRAY_TASK_COUNT", "3"}}));
  ASSERT_TRUE(stepped) << stepped.error().message;
  EXPECT_EQ(*stepped, (Shard{2, 3}));
  const auto between = ResolveShard(std::nullopt, Env({{"SLURM_ARRAY_TASK_ID", "12"},
                                                       {"SLURM_ARRAY_TASK_MIN", "10"},
                                                       {"SLURM_ARRAY_TASK_STEP", "5"},
                                                       {"SLURM_ARRAY_TASK_COUNT", "3"}}));
  ASSERT_FALSE(between);
  EXPECT_EQ(between.error().message,
            "error: SLURM_ARRAY_TASK_ID=12 is not a task of the array from 10 in steps of 5 "
            "(SLURM_ARRAY_TASK_MIN, SLURM_ARRAY_TASK_STEP)");
}

// The same precedence as the other variables: the flag's total, then GoogleTest's and ours before
// Slurm's; GoogleTest's and Kubernetes' index before Slurm's.
TEST(ResolveShardTest, SlurmComesAfterTheOtherVariables) {
  const std::map<std::string, std::string> slurm = {{"SLURM_ARRAY_TASK_ID", "1"},
                                                    {"SLURM_ARRAY_TASK_COUNT", "3"}};
  EXPECT_EQ(*ResolveShard("5", Env(slurm)), (Shard{1, 5}));
  auto with_gtest = slurm;
  with_gtest.insert({{"GTEST_SHARD_INDEX", "0"}, {"GTEST_TOTAL_SHARDS", "2"}});
  EXPECT_EQ(*ResolveShard(std::nullopt, Env(with_gtest)), (Shard{0, 2}));
  auto with_total = slurm;
  with_total.insert({"SHADECHECK_TOTAL_SHARDS", "4"});
  EXPECT_EQ(*ResolveShard(std::nullopt, Env(with_total)), (Shard{1, 4}));
  EXPECT_EQ(*ResolveShard("2/7", Env(slurm)), (Shard{2, 7}));
}

TEST(ResolveShardTest, IndexWithoutTotalIsError) {
  const auto shard = ResolveShard(std::nullopt, Env({{"JOB_COMPLETION_INDEX", "2"}}));
  ASSERT_FALSE(shard);
  EXPECT_EQ(shard.error().message,
            "error: JOB_COMPLETION_INDEX is set but not the number of shards (--shard N, "
            "GTEST_TOTAL_SHARDS, SHADECHECK_TOTAL_SHARDS or SLURM_ARRAY_TASK_COUNT)");
}

TEST(ResolveShardTest, TotalWithoutIndexIsError) {
  const auto shard = ResolveShard("3", Env({}));
  ASSERT_FALSE(shard);
  EXPECT_EQ(shard.error().message,
            "error: --shard gives the number of shards but no shard index is set (--shard I/N, "
            "GTEST_SHARD_INDEX, JOB_COMPLETION_INDEX or SLURM_ARRAY_TASK_ID)");
}

TEST(ResolveShardTest, IndexNotBelowTotalIsError) {
  const auto shard =
      ResolveShard(std::nullopt, Env({{"GTEST_SHARD_INDEX", "3"}, {"GTEST_TOTAL_SHARDS", "3"}}));
  ASSERT_FALSE(shard);
  EXPECT_EQ(shard.error().message,
            "error: shard index 3 (GTEST_SHARD_INDEX) is not below the number of shards 3 "
            "(GTEST_TOTAL_SHARDS)");
}

TEST(ResolveShardTest, BadValuesAreErrors) {
  EXPECT_EQ(ResolveShard("3/3", Env({})).error().message,
            "error: --shard '3/3': the index must be below the total (shards count from 0)");
  EXPECT_EQ(ResolveShard("a/3", Env({})).error().message,
            "error: --shard 'a/3': expected I/N with I a whole number from 0 up");
  EXPECT_EQ(ResolveShard("1/0", Env({})).error().message,
            "error: --shard '1/0': expected I/N or N with N a whole number from 1 up");
  EXPECT_EQ(ResolveShard(std::nullopt, Env({{"GTEST_SHARD_INDEX", "-1"}})).error().message,
            "error: GTEST_SHARD_INDEX='-1': not a whole number from 0 to 1000000");
}

}  // namespace
}  // namespace shadecheck
