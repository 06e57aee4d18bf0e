dmsnav_layer(NAME eval DEPS dmsnav::core dmsnav::bt dmsnav::sim dmsnav::nav nlohmann_json::nlohmann_json)
