# bench_smoke: lightlab-bench --quick must exit 0 and print its three tables and the ray-traced rows, --quick --rounds 2
# a ratio range and every round in its JSON; a bad option must exit 2 with a message. Run as
# cmake -DBENCH=<path to lightlab-bench> -P smoke_test.cmake.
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
foreach(name vertex perpixel flat lights32 overdraw blended fog default shadows)
  if(NOT out MATCHES "\n${name} ")
    message(FATAL_ERROR "lightlab-bench --quick printed no row for ${name}")
  endif()
endforeach()
# The memory bandwidth under the peak line (issue 29).
if(NOT out MATCHES "\nmemory: read [0-9.]+ GB/s, write [0-9.]+ GB/s on 1 thread; read [0-9.]+, write [0-9.]+ GB/s on [0-9]+ threads")
  message(FATAL_ERROR "lightlab-bench --quick printed no memory bandwidth line")
endif()
# The FMA peak with every thread at once: what the threads really get together (a number > 0).
if(NOT out MATCHES "\npeak measured on [0-9]+ threads together: [0-9]*[1-9][0-9.]* GFLOP/s, [0-9.]+x one thread")
  message(FATAL_ERROR "lightlab-bench --quick printed no peak-together line")
endif()
# The ray-traced row: POV-Ray's columns, or the line saying povray is missing.
if(NOT out MATCHES "Ray tracing" OR NOT (out MATCHES "\nraytrace +[0-9]+x[0-9]+ +[0-9]+ +[0-9.]+ "
                                         OR out MATCHES "POV-Ray is not installed"))
  message(FATAL_ERROR "lightlab-bench --quick printed no raytrace row")
endif()
# The radiosity rows: the Cornell box's solve (beside POV-Ray's, or the line saying it is
# missing) and the walkthrough's frames per second.
if(NOT out MATCHES "\nradiosity +[0-9.]+ " OR NOT out MATCHES "\nwalkthrough +[0-9.]+ ms/frame at 640x480: [0-9]+ frames/s")
  message(FATAL_ERROR "lightlab-bench --quick printed no radiosity or walkthrough row")
endif()
# The path tracer's row and its rays per second.
if(NOT out MATCHES "\npathtrace +[0-9]+x[0-9]+ +[0-9]+ +[0-9.]+ +[0-9.]+ ")
  message(FATAL_ERROR "lightlab-bench --quick printed no pathtrace row")
endif()
# The studio's target: its row and its frames per second.
if(NOT out MATCHES "\nraytrace640 +[0-9]+x[0-9]+ " OR NOT out MATCHES "raytrace640: lightlab [0-9.]+ frames/s")
  message(FATAL_ERROR "lightlab-bench --quick printed no raytrace640 row or frames/s")
endif()

# Photon mapping's row (the glass box, 160x120 under --quick).
if(NOT out MATCHES "\nphoton +[0-9]+x[0-9]+ +[0-9]+ threads +[0-9.]+ s")
  message(FATAL_ERROR "lightlab-bench --quick printed no photon row")
endif()
# Its comparison with POV-Ray's radiosity + photons (or the line saying POV-Ray is missing).
if(NOT out MATCHES "\nlightlab photon \\(final gather\\) +[0-9.]+ +[0-9.]+ +[0-9.]+ "
   OR NOT out MATCHES "\nPOV-Ray radiosity \\+ photons +([0-9.]+|- )")
  message(FATAL_ERROR "lightlab-bench --quick printed no photon comparison with POV-Ray")
endif()

# Rounds: two per thread count, the ratio printed with its range, every round in the JSON.
set(json "${CMAKE_CURRENT_BINARY_DIR}/bench_smoke_rounds.json")
execute_process(COMMAND ${BENCH} --quick --rounds 2 --scenes default --json ${json}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "lightlab-bench --quick --rounds 2 exited with ${rc}: ${err}")
endif()
if(NOT out MATCHES "2 rounds per scene"
   OR NOT out MATCHES "\n(default [^\n]*× \\([0-9.]+–[0-9.]+\\))")
  message(FATAL_ERROR "lightlab-bench --quick --rounds 2 printed no ratio range:\n${out}")
endif()
file(READ "${json}" doc)
file(REMOVE "${json}")
foreach(engine lightlab llvmpipe)
  foreach(threads 1 2)
    string(JSON n LENGTH "${doc}" scenes 0 ${engine} ${threads} rounds)
    if(NOT n EQUAL 2)
      message(FATAL_ERROR "JSON: ${engine} at ${threads} threads has ${n} rounds (expected 2)")
    endif()
  endforeach()
endforeach()
string(JSON n LENGTH "${doc}" scenes 0 llvmpipe_over_lightlab 2 rounds)
if(NOT n EQUAL 2)
  message(FATAL_ERROR "JSON: ${n} per-round ratios (expected 2)")
endif()

execute_process(COMMAND ${BENCH} --scenes vertex,nope RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "unknown scene 'nope'")
  message(FATAL_ERROR "lightlab-bench --scenes vertex,nope: exit ${rc}, '${err}' (expected 2)")
endif()
execute_process(COMMAND ${BENCH} --frames 0 RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "frames")
  message(FATAL_ERROR "lightlab-bench --frames 0: exit ${rc}, '${err}' (expected 2)")
endif()
execute_process(COMMAND ${BENCH} --rounds 0 RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "rounds")
  message(FATAL_ERROR "lightlab-bench --rounds 0: exit ${rc}, '${err}' (expected 2)")
endif()
