# Runs `dmsnav run SCENARIO --system none --seed 7 --json` twice and fails unless both print the
# same JSON once wall_time is blanked (SPEC 11.1, issue 2 item 18).
foreach(i 1 2)
  execute_process(COMMAND ${DMSNAV} run ${SCENARIO} --system none --seed 7 --json
                  OUTPUT_VARIABLE out${i} RESULT_VARIABLE rc${i})
  if(NOT rc${i} EQUAL 0)
    message(FATAL_ERROR "dmsnav run exited with ${rc${i}}")
  endif()
  string(REGEX REPLACE "\"wall_time\":[0-9.eE+-]+" "\"wall_time\":0" out${i} "${out${i}}")
endforeach()
if(NOT out1 STREQUAL out2)
  message(FATAL_ERROR "outputs differ:\n${out1}\n${out2}")
endif()
string(FIND "${out1}" "\"scenario\":\"dynamic_world_peds_1.0\"" at)
if(at EQUAL -1)
  message(FATAL_ERROR "not the episode JSON:\n${out1}")
endif()
message(STATUS "identical: ${out1}")
