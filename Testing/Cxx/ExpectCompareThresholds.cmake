# scanshade compare on grey PNGs with vtkImageDifference's semantics, as the baseline tests run
# it: a sphere on backgrounds 100, 102 and 103 grey levels. With --pixel-threshold 2 --no-shift
# --no-averaging --threshold 0 a difference of 2 levels passes and one of 3 fails; --exact
# passes only the same image. (VTK 9.1's vtkImageDifference compares RGB images only: a grey
# one failed every comparison, its own too, until compare gave it three channels.)
file(MAKE_DIRECTORY "${OUTPUT_DIR}")
# Each level with its intensity, level / 255 to six decimals: lround(v * 255) gives it back.
foreach(case IN ITEMS "100|0.392157" "102|0.400000" "103|0.403922")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 level)
  list(GET parts 1 background)
  execute_process(COMMAND "${SCANSHADE}" render --source sphere --resolution 16 --size 64x64
      --background "${background}" -o "${OUTPUT_DIR}/background-${level}.png"
    RESULT_VARIABLE result ERROR_VARIABLE err)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "render failed: ${err}")
  endif()
endforeach()

set(baseline_options --threshold 0 --pixel-threshold 2 --no-shift --no-averaging)
function(expect_compare expected name test baseline)
  execute_process(COMMAND "${SCANSHADE}" compare "${OUTPUT_DIR}/${test}.png"
      "${OUTPUT_DIR}/${baseline}.png" ${ARGN}
    RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT result EQUAL expected)
    message(FATAL_ERROR "${name}: exit status ${result}, expected ${expected}: ${out}${err}")
  endif()
  message(STATUS "${name}: ${out}")
endfunction()
expect_compare(0 "itself" background-100 background-100 ${baseline_options})
expect_compare(0 "2 levels apart" background-102 background-100 ${baseline_options})
expect_compare(1 "3 levels apart" background-103 background-100 ${baseline_options})
expect_compare(0 "itself, exact" background-100 background-100 --exact)
expect_compare(1 "2 levels apart, exact" background-102 background-100 --exact)
# VTK's defaults (per-pixel threshold 105, shifts and averaging, error 10): 3 levels pass.
expect_compare(0 "3 levels apart, VTK's defaults" background-103 background-100)
