# bench_smoke: lightlab-bench --quick must exit 0 and print its three tables; a bad option must
# exit 2 with a message. Run as cmake -DBENCH=<path to lightlab-bench> -P smoke_test.cmake.
execute_process(COMMAND ${BENCH} --quick RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "lightlab-bench --quick exited with ${rc}: ${err}")
endif()
foreach(expected "Speed and agreement" "llvmpipe/lightlab" "Thread scaling" "lightlab stages"
                 "GFLOP/s per core" "Mesa: llvmpipe")
  string(FIND "${out}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "lightlab-bench --quick printed no '${expected}'")
  endif()
endforeach()
foreach(name vertex perpixel flat lights32 overdraw default)
  if(NOT out MATCHES "\n${name} ")
    message(FATAL_ERROR "lightlab-bench --quick printed no row for ${name}")
  endif()
endforeach()

execute_process(COMMAND ${BENCH} --scenes vertex,nope RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "unknown scene 'nope'")
  message(FATAL_ERROR "lightlab-bench --scenes vertex,nope: exit ${rc}, '${err}' (expected 2)")
endif()
execute_process(COMMAND ${BENCH} --frames 0 RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "frames")
  message(FATAL_ERROR "lightlab-bench --frames 0: exit ${rc}, '${err}' (expected 2)")
endif()
