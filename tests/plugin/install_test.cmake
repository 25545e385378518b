# Installs the build tree into a clean prefix, builds examples/plugins against it from a clean
# folder with find_package(scn), and runs the installed scn on a scenario using its kind.
# -D SCN_BINARY_DIR, SCN_SOURCE_DIR, WORK_DIR, GENERATOR, BUILD_TYPE, CXX_FLAGS
set(prefix ${WORK_DIR}/prefix)
set(example ${WORK_DIR}/example)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

function(step name)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${name} failed (${rc}):\n${out}\n${err}")
  endif()
  set(step_out "${out}" PARENT_SCOPE)
  set(step_err "${err}" PARENT_SCOPE)
endfunction()

function(expect text what)
  string(FIND "${text}" "${what}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "expected '${what}' in:\n${text}")
  endif()
endfunction()

step("install" ${CMAKE_COMMAND} --install ${SCN_BINARY_DIR} --prefix ${prefix})
step("configure example" ${CMAKE_COMMAND} -S ${SCN_SOURCE_DIR}/examples/plugins -B ${example} -G ${GENERATOR}
     -DCMAKE_BUILD_TYPE=${BUILD_TYPE} -DCMAKE_PREFIX_PATH=${prefix} "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}")
step("build example" ${CMAKE_COMMAND} --build ${example})

# The installed scn finds its shipped plug-ins in the install tree, the example on --plugin-path.
step("scn plugins" ${CMAKE_COMMAND} -E env --unset=SCN_PLUGIN_PATH
     ${prefix}/bin/scn plugins --json --plugin-path ${example})
expect("${step_out}" "\"name\": \"tension_winch\"")
expect("${step_out}" "\"file\": \"${example}/libtension_winch.so\"")
expect("${step_out}" "\"file\": \"${prefix}/lib/scn/plugins/libscn_actors.so\"")
expect("${step_out}" "\"errors\": []")

step("scn lint" ${prefix}/bin/scn lint --plugin-path ${example} ${SCN_SOURCE_DIR}/examples/plugins/winch.scn)
step("scn plan" ${prefix}/bin/scn plan --plugin-path ${example} ${SCN_SOURCE_DIR}/examples/plugins/winch.scn)
expect("${step_out}" "Hold")
expect("${step_out}" "Hoist")
# The whole scenario runs with the plug-in: every action ends, the luff reaches 40 deg.
step("scn run" ${prefix}/bin/scn run --plugin-path ${example} -q -o ${WORK_DIR}/winch_run
     ${SCN_SOURCE_DIR}/examples/plugins/winch.scn)
expect("${step_out}" "stop condition met")
file(READ ${WORK_DIR}/winch_run/summary.json summary)
string(JSON outcome GET "${summary}" actions 0 outcome)
string(JSON luff_end GET "${summary}" actions 0 end)
string(JSON max_tension GET "${summary}" wires 0 max_tension)
if(NOT outcome STREQUAL "done" OR luff_end LESS 18 OR luff_end GREATER 22)
  message(FATAL_ERROR "the luff (10 deg at 0.5 deg/s) should end near 20 s, got ${outcome} at ${luff_end}")
endif()
# A 50 t block: the winch holds 600 kN, the hoist lifts it; nothing near a snap load.
if(max_tension GREATER 1500000)
  message(FATAL_ERROR "W1's maximum tension ${max_tension} N is far above the block's weight")
endif()

# Without the plug-in, lint names the unknown kind.
execute_process(COMMAND ${prefix}/bin/scn lint ${SCN_SOURCE_DIR}/examples/plugins/winch.scn
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "lint without the plug-in should fail")
endif()
expect("${out}" "unknown actor kind 'tension_winch'")
message(STATUS "install + out-of-tree plug-in: ok")
