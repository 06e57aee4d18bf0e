# The supervisory system (SPEC 8): sensor monitor, data store, velocity mux, navigation services,
# battery and planner checks, the main supervisor tree and its nodes.
# The simulator is a test dependency only: the integration tests run the supervisor beside the
# navigation stack in the house world; the library itself never sees sim (STYLE 2).
dmsnav_layer(NAME supervisor DEPS dmsnav::core dmsnav::bt dmsnav::nav TEST_DEPS dmsnav::sim
             PCH <yaml-cpp/yaml.h>)
