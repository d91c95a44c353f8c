# Run by the tests scanshade_add_image_test adds: render, then compare (or regenerate).
# Lists arrive joined with ^^ so that they survive the command line.
string(REPLACE "^^" ";" render_args "${RENDER_ARGS}")
string(REPLACE "^^" ";" compare_args "${COMPARE_ARGS}")
get_filename_component(output_dir "${OUTPUT}" DIRECTORY)
file(MAKE_DIRECTORY "${output_dir}")

execute_process(COMMAND "${SCANSHADE}" render ${render_args} -o "${OUTPUT}"
  RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "scanshade render failed (${result}): ${err}")
endif()

if("$ENV{SCANSHADE_REGENERATE_BASELINES}")
  configure_file("${OUTPUT}" "${BASELINE}" COPYONLY)
  message(STATUS "regenerated ${BASELINE}")
  return()
endif()
if(NOT EXISTS "${BASELINE}")
  message(FATAL_ERROR "no baseline ${BASELINE}; the test image is ${OUTPUT} "
    "(SCANSHADE_REGENERATE_BASELINES=1 ctest -L baseline writes it)")
endif()

string(REGEX REPLACE "\\.[^.]*$" "-diff.png" diff "${OUTPUT}")
file(REMOVE "${diff}")
execute_process(COMMAND "${SCANSHADE}" compare "${OUTPUT}" "${BASELINE}" ${compare_args} --diff "${diff}"
  RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT result EQUAL 0)
  message(FATAL_ERROR "the image differs from its baseline; see ${OUTPUT} and ${diff}")
endif()
