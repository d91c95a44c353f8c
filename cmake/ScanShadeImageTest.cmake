# scanshade_add_image_test: a CTest regression test that renders a scene with the scanshade
# command line and compares it with a baseline image.
#
#   scanshade_add_image_test(NAME <test name>
#     ARGS <scanshade render options, without -o>
#     BASELINE <baseline .png or .vti>
#     [THRESHOLD <t>]            # default 0: no pixel beyond PIXEL_THRESHOLD
#     [PIXEL_THRESHOLD <p>]      # default 2 grey levels
#     [EXACT])                   # bit-identical images instead
#
# The test image (and, on failure, <name>-diff.png) is left in
# ${CMAKE_CURRENT_BINARY_DIR}/Images. With the environment variable
# SCANSHADE_REGENERATE_BASELINES=1 the test writes its image over the baseline instead of
# comparing: `SCANSHADE_REGENERATE_BASELINES=1 ctest -L baseline`. The test carries the label
# "baseline". The command line is ScanShade_EXECUTABLE (set by ScanShadeConfig.cmake) or the
# in-tree target scanshade.
set(_scanshade_image_test_script "${CMAKE_CURRENT_LIST_DIR}/ScanShadeRunImageTest.cmake")

function(scanshade_add_image_test)
  cmake_parse_arguments(PARSE_ARGV 0 arg "EXACT" "NAME;BASELINE;THRESHOLD;PIXEL_THRESHOLD" "ARGS")
  if(NOT arg_NAME OR NOT arg_BASELINE OR NOT arg_ARGS)
    message(FATAL_ERROR "scanshade_add_image_test needs NAME, ARGS and BASELINE")
  endif()
  if(NOT DEFINED arg_THRESHOLD)
    set(arg_THRESHOLD 0)
  endif()
  if(NOT DEFINED arg_PIXEL_THRESHOLD)
    set(arg_PIXEL_THRESHOLD 2)
  endif()
  if(TARGET scanshade)
    set(executable "$<TARGET_FILE:scanshade>")
  elseif(ScanShade_EXECUTABLE)
    set(executable "${ScanShade_EXECUTABLE}")
  else()
    message(FATAL_ERROR "scanshade_add_image_test: no scanshade executable (find_package(ScanShade))")
  endif()
  get_filename_component(extension "${arg_BASELINE}" LAST_EXT)
  set(output "${CMAKE_CURRENT_BINARY_DIR}/Images/${arg_NAME}${extension}")
  if(arg_EXACT)
    set(compare_args "--exact")
  else()
    set(compare_args "--threshold^^${arg_THRESHOLD}^^--pixel-threshold^^${arg_PIXEL_THRESHOLD}^^--no-shift^^--no-averaging")
  endif()
  string(REPLACE ";" "^^" render_args "${arg_ARGS}")
  add_test(NAME "${arg_NAME}"
    COMMAND "${CMAKE_COMMAND}"
      "-DSCANSHADE=${executable}"
      "-DRENDER_ARGS=${render_args}"
      "-DCOMPARE_ARGS=${compare_args}"
      "-DBASELINE=${arg_BASELINE}"
      "-DOUTPUT=${output}"
      -P "${_scanshade_image_test_script}")
  set_tests_properties("${arg_NAME}" PROPERTIES LABELS baseline)
endfunction()
