#pragma once
/// EpisodeResult <-> the JSON of SPEC 11.1 (one line of results.jsonl, `run --json`).

#include <nlohmann/json.hpp>

#include "dmsnav/eval/episode.hpp"

namespace dmsnav::eval {

nlohmann::ordered_json toJson(const EpisodeResult& result);
/// Parses a results.jsonl line back; throws InputError on a malformed one.
EpisodeResult episodeFromJson(const nlohmann::json& json);

}  // namespace dmsnav::eval
