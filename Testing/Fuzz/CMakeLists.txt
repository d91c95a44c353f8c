# Fuzzing (issue 7). FuzzRender turns bytes into a mesh, camera, lights and settings and runs the
# core renderer and vtkBoundaryAwareNormals (see FuzzRender.cxx for the oracles).
#  - With -DSCANSHADE_LIBFUZZER=ON and clang (scripts/fuzz.sh) it is a libFuzzer binary.
#  - Otherwise it replays files: the test Fuzz.SeedCorpus runs the committed corpus, so every
#    build (the sanitizer build included) checks the seeds.
option(SCANSHADE_LIBFUZZER "Build FuzzRender as a libFuzzer target (needs clang)" OFF)
set(corpus "${CMAKE_CURRENT_SOURCE_DIR}/corpus")
if(SCANSHADE_LIBFUZZER)
  add_executable(FuzzRender FuzzRender.cxx)
  target_compile_options(FuzzRender PRIVATE -fsanitize=fuzzer)
  target_link_options(FuzzRender PRIVATE -fsanitize=fuzzer)
else()
  add_executable(FuzzRender FuzzRender.cxx FuzzReplayMain.cxx)
endif()
target_link_libraries(FuzzRender PRIVATE ScanShadeCore)
if(TARGET ScanShade::Filters AND NOT "vtkBoundaryAwareNormals" IN_LIST SCANSHADE_DEV_SKIP_CLASSES)
  target_link_libraries(FuzzRender PRIVATE ScanShade::Filters VTK::CommonCore
    VTK::CommonDataModel VTK::CommonExecutionModel)
  target_compile_definitions(FuzzRender PRIVATE SCANSHADE_FUZZ_NORMALS)
endif()
if(SCANSHADE_LIBFUZZER)
  add_test(NAME Fuzz.SeedCorpus COMMAND FuzzRender -runs=0 "${corpus}")
else()
  add_test(NAME Fuzz.SeedCorpus COMMAND FuzzRender "${corpus}")
endif()
set_tests_properties(Fuzz.SeedCorpus PROPERTIES LABELS "fuzz" TIMEOUT 300)
