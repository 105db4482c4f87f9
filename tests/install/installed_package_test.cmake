# ctest installed_package: installs the build tree into a fresh prefix and
# builds examples/cpp against it with find_package(clm), then runs it.
# Called with -DCLM_BUILD_DIR, -DCLM_SOURCE_DIR, -DCLM_WORK_DIR.
file(REMOVE_RECURSE ${CLM_WORK_DIR})
set(prefix ${CLM_WORK_DIR}/prefix)

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "failed (${status}): ${ARGN}\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

run(${CMAKE_COMMAND} --install ${CLM_BUILD_DIR} --prefix ${prefix})
foreach(file include/clm/proofs/verify_report.h include/clm/geometry/path.h include/clm/parallel/worker_process.h lib/cmake/clm/clmConfig.cmake bin/clm)
  if(NOT EXISTS ${prefix}/${file})
    message(FATAL_ERROR "cmake --install did not write ${file}")
  endif()
endforeach()
if(EXISTS ${prefix}/include/clm/proofs/internal)
  message(FATAL_ERROR "internal headers were installed")
endif()
run(${CMAKE_COMMAND} -S ${CLM_SOURCE_DIR}/examples/cpp -B ${CLM_WORK_DIR}/build -DCMAKE_PREFIX_PATH=${prefix}
    -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${CLM_WORK_DIR}/build)
run(${CLM_WORK_DIR}/build/verify_hand_made_plan)
# The example's plan covers its corridor: the report says so.
string(FIND "${last_output}" "\"gap_free\": true" found)
if(found EQUAL -1)
  message(FATAL_ERROR "the example's report does not say gap_free true:\n${last_output}")
endif()
message(STATUS "installed package: example built and run")
