# Accuracy against analytic references, and the work-precision benchmark (issue 6).
#
#   AccuracyBenchmark   the full sweep (not a test): CSV, Markdown and a gnuplot log-log plot in
#                       Results/. `ninja accuracy-benchmark` runs it under xvfb-run.
#   TestAccuracy        the reduced sweep behind the Accuracy.* tests (label `accuracy`).
find_package(Threads REQUIRED)
find_program(SCANSHADE_XVFB_RUN xvfb-run)
find_program(SCANSHADE_GNUPLOT gnuplot)

add_library(ScanShadeAccuracy STATIC
  AccuracyHarness.cxx
  AccuracyMeshes.cxx
  AccuracyReference.cxx
  AccuracySweep.cxx
  AnalyticSurfaces.cxx
  ErrorMetrics.cxx
  Polynomial.cxx)
target_include_directories(ScanShadeAccuracy PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(ScanShadeAccuracy PUBLIC ScanShadeCore Threads::Threads
  VTK::CommonCore VTK::CommonDataModel VTK::IOImage VTK::RenderingCore VTK::RenderingOpenGL2)
target_compile_options(ScanShadeAccuracy PRIVATE -Wall -Wextra)
# The OpenGL factory overrides (vtkRenderWindow -> vtkXOpenGLRenderWindow) for the harness.
vtk_module_autoinit(TARGETS ScanShadeAccuracy MODULES VTK::RenderingOpenGL2)

foreach(program IN ITEMS AccuracyBenchmark TestAccuracy)
  add_executable(${program} ${program}.cxx)
  target_link_libraries(${program} PRIVATE ScanShadeAccuracy)
  target_compile_options(${program} PRIVATE -Wall -Wextra)
  vtk_module_autoinit(TARGETS ${program} MODULES VTK::RenderingOpenGL2)
endforeach()
target_compile_definitions(AccuracyBenchmark PRIVATE
  "SCANSHADE_GNUPLOT=\"${SCANSHADE_GNUPLOT}\""
  "SCANSHADE_ACCURACY_SOURCE_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}\"")

# The full sweep, writing into the source tree's Results/ (committed).
if(SCANSHADE_XVFB_RUN)
  set(accuracy_launcher ${SCANSHADE_XVFB_TEST} -s "-screen 0 1280x1024x24")
endif()
add_custom_target(accuracy-benchmark
  COMMAND ${accuracy_launcher} $<TARGET_FILE:AccuracyBenchmark>
    --output-dir "${CMAKE_CURRENT_SOURCE_DIR}/Results"
  DEPENDS AccuracyBenchmark
  USES_TERMINAL
  COMMENT "Accuracy benchmark: the full work-precision sweep (a few minutes)")

# The reduced sweep. Each test asserts what Results/accuracy.md claims.
function(scanshade_accuracy_test name)
  cmake_parse_arguments(arg "WILL_FAIL;XVFB" "" "ARGS" ${ARGN})
  set(launcher)
  if(arg_XVFB)
    set(launcher ${accuracy_launcher})
  endif()
  add_test(NAME Accuracy.${name} COMMAND ${launcher} $<TARGET_FILE:TestAccuracy> ${arg_ARGS})
  set_tests_properties(Accuracy.${name} PROPERTIES LABELS accuracy TIMEOUT 120)
  if(arg_XVFB)
    # xvfb-run -a started twice at once can race for a display: one window test at a time.
    set_tests_properties(Accuracy.${name} PROPERTIES RESOURCE_LOCK xvfb)
  endif()
  if(arg_WILL_FAIL)
    set_tests_properties(Accuracy.${name} PROPERTIES WILL_FAIL TRUE)
  endif()
endfunction()

scanshade_accuracy_test(QuarticRoots ARGS quartic)
scanshade_accuracy_test(WaveMarching ARGS wave)
scanshade_accuracy_test(ReferenceConverges ARGS reference)
# The same check with the reference traced half a pixel off the pixel centres must fail.
scanshade_accuracy_test(ReferenceDetectsHalfPixelShift WILL_FAIL ARGS reference --shift 0.5)
scanshade_accuracy_test(Orders ARGS orders)
# The same fit judged against a wrong theory (flat shading of order 1, slope -1) must fail.
scanshade_accuracy_test(OrdersDetectWrongTheory WILL_FAIL ARGS orders --flat-theory -1.0)
scanshade_accuracy_test(MethodRanking ARGS ranking)
if(SCANSHADE_XVFB_RUN)
  scanshade_accuracy_test(VtkOpenGLAgrees XVFB ARGS vtk)
endif()
