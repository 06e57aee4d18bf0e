#pragma once
/// EpisodeResult <-> the JSON of SPEC 11.1 (one line of results.jsonl, `run --json`).

#include <nlohmann/json.hpp>

#include "dmsnav/eval/episode.hpp"

namespace dmsnav::eval {

nlohmann::ordered_json toJson(const EpisodeResult& result);
/// Parses a results.jsonl line back; throws InputError on a malformed one. nlohmann::json sorts
/// object keys, so this overload returns expectations and event fields in alphabetical order.
EpisodeResult episodeFromJson(const nlohmann::json& json);
/// The same from an order-preserving parse (`nlohmann::ordered_json::parse(line)`): then
/// toJson(episodeFromJson(j)) reproduces the line exactly.
EpisodeResult episodeFromJson(const nlohmann::ordered_json& json);

}  // namespace dmsnav::eval
