# The command line on bad input: exit status non-zero, exactly one line on stderr, and no
# output file written. And thread-count determinism through the command line, bit for bit.
set(bad "${PROJECT_SOURCE_DIR}/Data/Bad")
set(out "${CMAKE_CURRENT_BINARY_DIR}/CommandLine")
set(cases
  "UnknownOption|render^^--source^^sphere^^--bogus^^-o^^${out}/unknown.png"
  "MalformedNumber|render^^--kd^^0.7x^^-o^^${out}/malformed.png"
  "NaNNumber|render^^--ks^^nan^^-o^^${out}/nan-number.png"
  "MissingFile|render^^--input^^${bad}/does-not-exist.vtp^^-o^^${out}/missing.png"
  "UnreadableFile|render^^--input^^${bad}/garbage.stl^^-o^^${out}/garbage.png"
  "NaNCoordinates|render^^--input^^${bad}/nan-point.vtk^^-o^^${out}/nan.png"
  "MissingPoint|render^^--input^^${bad}/missing-point.vtk^^-o^^${out}/missing-point.png"
  "EmptyMesh|render^^--input^^${bad}/no-polygons.vtk^^-o^^${out}/empty.png"
  "ZeroSize|render^^--size^^0x10^^-o^^${out}/zero.png"
  "SizeBeyondCap|render^^--size^^20000x20000^^-o^^${out}/huge.png"
  "NegativeLight|render^^--light^^1,2,3,-1^^-o^^${out}/negative.png"
  "BadOutputExtension|render^^-o^^${out}/image.jpg"
  "NoOutput|render^^--source^^sphere"
  "UnknownCommand|paint^^-o^^${out}/paint.png"
  "MissingBumpArray|render^^--bump-array^^height^^-o^^${out}/bump-array.png"
  "MissingBumpMap|render^^--bump-map^^${bad}/does-not-exist.png^^-o^^${out}/bump-map.png"
  "BumpMapWithoutTexCoords|render^^--input^^${bad}/no-tcoords.vtk^^--bump-map^^${PROJECT_SOURCE_DIR}/Data/BumpMaps/dimples.png^^-o^^${out}/no-tcoords.png")
# One test per "Name|arguments joined with ^^" case; the file after -o must not appear.
function(scanshade_add_rejection_tests label)
  foreach(case IN LISTS ARGN)
    string(REPLACE "|" ";" parts "${case}")
    list(GET parts 0 name)
    list(GET parts 1 arguments)
    string(REGEX MATCH "-o\\^\\^[^^]+$" output_option "${arguments}")
    string(REPLACE "-o^^" "" output "${output_option}")
    add_test(NAME CommandLine.Rejects${name}
      COMMAND "${CMAKE_COMMAND}" "-DSCANSHADE=$<TARGET_FILE:scanshade>" "-DARGS=${arguments}"
        "-DOUTPUT=${output}" -P "${CMAKE_CURRENT_SOURCE_DIR}/ExpectRejected.cmake")
    if(label)
      set_tests_properties(CommandLine.Rejects${name} PROPERTIES LABELS "${label}")
    endif()
  endforeach()
endfunction()
scanshade_add_rejection_tests("" ${cases})

add_test(NAME CommandLine.ThreadDeterminism
  COMMAND "${CMAKE_COMMAND}" "-DSCANSHADE=$<TARGET_FILE:scanshade>" "-DOUTPUT_DIR=${out}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/ExpectThreadDeterminism.cmake")
add_test(NAME CommandLine.CompareThresholds
  COMMAND "${CMAKE_COMMAND}" "-DSCANSHADE=$<TARGET_FILE:scanshade>" "-DOUTPUT_DIR=${out}/compare"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/ExpectCompareThresholds.cmake")
add_test(NAME CommandLine.Help COMMAND scanshade render --help)
set_tests_properties(CommandLine.Help PROPERTIES PASS_REGULAR_EXPRESSION "--attenuation")

# Issue 7 (the numerical stability suite): more bad input, each rejected with one stderr line
# and no file. Label "extreme" as well, so the sanitizer build runs them.
set(extreme_cases
  "InfiniteCoordinates|render^^--input^^${bad}/inf-point.vtk^^-o^^${out}/inf.png"
  "ShortNormalsFile|render^^--input^^${bad}/short-normals.vtk^^-o^^${out}/short-normals.png"
  "NonPolyDataInput|render^^--input^^${bad}/image-data.vtk^^-o^^${out}/image-data.png"
  "NonPolyDataXml|render^^--input^^${bad}/image-data.vtp^^-o^^${out}/image-data-xml.png"
  "EmptyFile|render^^--input^^${bad}/empty.vtk^^-o^^${out}/empty-file.png"
  "ZeroHeight|render^^--size^^10x0^^-o^^${out}/zero-height.png"
  "NegativeWidth|render^^--size^^-5x10^^-o^^${out}/negative-width.png"
  "OneRowBeyondCap|render^^--size^^16384x16385^^-o^^${out}/one-row.png"
  "HugeWidth|render^^--size^^99999999999x2^^-o^^${out}/huge-width.png"
  "InfiniteLight|render^^--light^^inf,0,0^^-o^^${out}/inf-light.png"
  "NaNLightIntensity|render^^--light^^1,2,3,nan^^-o^^${out}/nan-light.png"
  "ZeroDirectionalLight|render^^--directional-light^^0,0,0^^-o^^${out}/zero-direction.png"
  "NegativeAttenuationK|render^^--attenuation^^lecture^^--attenuation-k^^-1^^-o^^${out}/k.png"
  "InfiniteShininess|render^^--shininess^^inf^^-o^^${out}/inf-shininess.png"
  "OverflowingNumber|render^^--ambient^^1e400^^-o^^${out}/overflow.png"
  "ZeroViewAngle|render^^--view-angle^^0^^-o^^${out}/zero-angle.png"
  "StraightViewAngle|render^^--view-angle^^180^^-o^^${out}/straight-angle.png"
  "NegativeThreads|render^^--threads^^-1^^-o^^${out}/threads.png"
  "CameraOnFocalPoint|render^^--camera-position^^0,0,5^^--focal-point^^0,0,5^^-o^^${out}/eye.png"
  "NaNCamera|render^^--camera-position^^nan,0,5^^-o^^${out}/nan-camera.png"
  "NaNBackground|render^^--background^^nan^^-o^^${out}/nan-background.png"
  "CameraAtFocalPointOrigin|render^^--camera-position^^0,0,0^^--focal-point^^0,0,0^^-o^^${out}/origin.png"
  "ViewUpAlongView|render^^--camera-position^^0,0,5^^--view-up^^0,0,1^^-o^^${out}/up.png"
  "ResolutionBeyondCap|render^^--resolution^^4097^^-o^^${out}/resolution.png"
  # Finite doubles beyond float range: inf in the core's float shading, NaN pixels after 0 * inf.
  "SpecularBeyondFloat|render^^--ks^^1e39^^--no-clamp^^-o^^${out}/ks-beyond-float.vti"
  "LightBeyondFloat|render^^--light^^1,1,1,1e308^^--no-clamp^^-o^^${out}/light-beyond-float.vti"
  # Files VTK's readers take on trust: they crashed the program, or lost data silently.
  "TruncatedAsciiPly|render^^--input^^${bad}/short.ply^^-o^^${out}/short-ply.png"
  "TruncatedBinaryPly|render^^--input^^${bad}/truncated-binary.ply^^-o^^${out}/binary-ply.png"
  "HugePlyCount|render^^--input^^${bad}/huge-count.ply^^-o^^${out}/huge-ply.png"
  "TruncatedBinaryStl|render^^--input^^${bad}/truncated.stl^^-o^^${out}/truncated-stl.png"
  "NaNObjVertex|render^^--input^^${bad}/nan-vertex.obj^^-o^^${out}/nan-obj.png"
  "ShortObjVertex|render^^--input^^${bad}/two-coordinates.obj^^-o^^${out}/short-obj.png"
  "TruncatedPngBumpMap|render^^--bump-map^^${bad}/truncated.png^^-o^^${out}/truncated-png.png"
  "EmptyPngBumpMap|render^^--bump-map^^${bad}/empty.png^^-o^^${out}/empty-png.png"
  "CorruptPngCompare|compare^^${bad}/corrupt-data.png^^${bad}/corrupt-data.png"
  "TruncatedVtiCompare|compare^^${bad}/truncated.vti^^${bad}/truncated.vti^^--exact")
scanshade_add_rejection_tests(extreme ${extreme_cases})
add_test(NAME CommandLine.RejectsNoCommand
  COMMAND "${CMAKE_COMMAND}" "-DSCANSHADE=$<TARGET_FILE:scanshade>" "-DARGS="
    -P "${CMAKE_CURRENT_SOURCE_DIR}/ExpectRejected.cmake")
# Looking straight down: the reset camera's view-up (0,1,0) is along the view, so another axis
# takes its place (a degenerate view drew nothing before).
add_test(NAME CommandLine.TopDownCamera
  COMMAND scanshade render --camera-position 0,5,0 --size 64x64 --stats -o "${out}/top-down.png")
set_tests_properties(CommandLine.TopDownCamera PROPERTIES
  PASS_REGULAR_EXPRESSION "\"pixels_shaded\": [1-9]")
add_test(NAME CommandLine.AcceptsMeshVariants
  COMMAND "${CMAKE_COMMAND}" "-DSCANSHADE=$<TARGET_FILE:scanshade>"
    "-DMESHES=${PROJECT_SOURCE_DIR}/Data/Meshes" "-DOUTPUT_DIR=${out}/mesh-variants"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/ExpectAcceptedMeshes.cmake")
add_test(NAME CommandLine.CompareSafety
  COMMAND "${CMAKE_COMMAND}" "-DSCANSHADE=$<TARGET_FILE:scanshade>"
    "-DDATA=${PROJECT_SOURCE_DIR}/Data/Compare" "-DOUTPUT_DIR=${out}/compare-safety"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/ExpectCompareSafety.cmake")
