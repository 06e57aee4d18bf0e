#include "dmsnav/eval/shard.hpp"

#include <cstdlib>

#include "dmsnav/core/error.hpp"

namespace dmsnav::eval {
namespace {

std::optional<std::size_t> parseCount(const std::string& text) {
  if (text.empty() || text.size() > 12 ||
      text.find_first_not_of("0123456789") != std::string::npos) {
    return std::nullopt;
  }
  return static_cast<std::size_t>(std::stoull(text));
}

std::size_t envNumber(const EnvLookup& env, const std::string& name) {
  const std::optional<std::string> value = env(name);
  const std::optional<std::size_t> number = value ? parseCount(*value) : std::nullopt;
  if (!number) {
    throw InputError("--shard", 0, name, "a non-negative integer in the environment",
                     value.value_or("unset"));
  }
  return *number;
}

Shard checked(std::size_t index, std::size_t count, const std::string& source) {
  if (count == 0 || index >= count) {
    throw InputError("--shard", 0, source, "an index I and count N with 0 <= I < N",
                     std::to_string(index) + "/" + std::to_string(count));
  }
  return Shard{index, count};
}

Shard slurmShard(const EnvLookup& env) {
  const std::size_t id = envNumber(env, "SLURM_ARRAY_TASK_ID");
  std::size_t min = 0;
  if (env("SLURM_ARRAY_TASK_MIN")) min = envNumber(env, "SLURM_ARRAY_TASK_MIN");
  std::size_t count = 0;
  if (env("SLURM_ARRAY_TASK_COUNT")) {
    count = envNumber(env, "SLURM_ARRAY_TASK_COUNT");
  } else if (env("SLURM_ARRAY_TASK_MAX")) {
    count = envNumber(env, "SLURM_ARRAY_TASK_MAX") - min + 1;
  } else {
    throw InputError("--shard", 0, "SLURM_ARRAY_TASK_COUNT",
                     "SLURM_ARRAY_TASK_COUNT or SLURM_ARRAY_TASK_MAX beside SLURM_ARRAY_TASK_ID",
                     "neither");
  }
  if (id < min) return checked(id, 0, "SLURM_ARRAY_TASK_ID");
  return checked(id - min, count, "SLURM_ARRAY_TASK_ID");
}

}  // namespace

EnvLookup processEnvironment() {
  return [](const std::string& name) -> std::optional<std::string> {
    const char* value = std::getenv(name.c_str());
    if (value == nullptr) return std::nullopt;
    return std::string(value);
  };
}

Shard parseShard(const std::string& text, const EnvLookup& env) {
  if (text == "auto") {
    if (env("SLURM_ARRAY_TASK_ID")) return slurmShard(env);
    if (env("JOB_COMPLETION_INDEX")) {
      return checked(envNumber(env, "JOB_COMPLETION_INDEX"), envNumber(env, kShardCountVariable),
                     "JOB_COMPLETION_INDEX");
    }
    throw InputError("--shard", 0, "auto",
                     "SLURM_ARRAY_TASK_ID (Slurm array) or JOB_COMPLETION_INDEX (Kubernetes "
                     "indexed Job) in the environment",
                     "neither");
  }
  const std::size_t slash = text.find('/');
  const auto index = parseCount(text.substr(0, slash));
  const auto count = slash == std::string::npos ? std::nullopt : parseCount(text.substr(slash + 1));
  if (!index || !count) throw InputError("--shard", 0, "", "I/N (e.g. 0/4) or auto", text);
  return checked(*index, *count, text);
}

std::vector<const EpisodeTask*> shardTasks(const CampaignPlan& plan, const Shard& shard) {
  std::vector<const EpisodeTask*> out;
  for (const EpisodeTask& task : plan.tasks) {
    if (task.index % shard.count == shard.index) out.push_back(&task);
  }
  return out;
}

std::string shardText(const Shard& shard) {
  return std::to_string(shard.index) + "/" + std::to_string(shard.count);
}

}  // namespace dmsnav::eval
