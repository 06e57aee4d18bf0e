#pragma once
/// Sharding (SPEC 11 `--shard I/N`): shard I of N runs the episodes whose canonical index i has
/// i mod N == I, a deterministic slice that spreads every scenario over all shards. I is 0-based,
/// like Slurm array task ids and Kubernetes completion indices.

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "dmsnav/eval/campaign_plan.hpp"

namespace dmsnav::eval {

struct Shard {
  std::size_t index{0};
  std::size_t count{1};
  bool operator==(const Shard&) const = default;
};

/// Reads an environment variable; nothing when unset. Injected so tests need no real environment.
using EnvLookup = std::function<std::optional<std::string>(const std::string&)>;
/// The process environment.
EnvLookup processEnvironment();

/// The environment variable naming the shard count for a Kubernetes indexed Job (Kubernetes sets
/// JOB_COMPLETION_INDEX but not the number of completions; the manifest sets this to it).
inline constexpr const char* kShardCountVariable = "DMSNAV_SHARD_COUNT";

/// `I/N` (0 <= I < N) or `auto`. `auto` reads, in order: a Slurm array job
/// (SLURM_ARRAY_TASK_ID with SLURM_ARRAY_TASK_COUNT, or SLURM_ARRAY_TASK_MIN/MAX; the index is
/// taken relative to MIN so `--array=1-10` works), then a Kubernetes indexed Job
/// (JOB_COMPLETION_INDEX with DMSNAV_SHARD_COUNT). InputError (field `--shard`) when malformed or
/// when `auto` finds neither.
Shard parseShard(const std::string& text, const EnvLookup& env);

/// The tasks of `plan` that belong to `shard`, in canonical order.
std::vector<const EpisodeTask*> shardTasks(const CampaignPlan& plan, const Shard& shard);

std::string shardText(const Shard& shard);

}  // namespace dmsnav::eval
