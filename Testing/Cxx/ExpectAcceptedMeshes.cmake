# The checks scanshade makes before VTK's readers read must not refuse valid variants: PLY with
# CRLF line ends and extra spaces, big-endian binary PLY, OBJ vertices with colours, binary STL
# whose header starts with "solid", whose count is 0xffffffff, or which is 0 with a byte after
# the last facet. Each file is the same two-triangle quad: every one must render, with 2
# triangles, bit-identical to the first.
# -DSCANSHADE=... -DMESHES=<source>/Data/Meshes -DOUTPUT_DIR=...
file(REMOVE_RECURSE "${OUTPUT_DIR}")
file(MAKE_DIRECTORY "${OUTPUT_DIR}")
set(files quad-crlf-spaces.ply quad-big-endian.ply quad-colours.obj quad-solid-header.stl
  quad-unknown-count.stl quad-zero-count-trailing.stl)
list(GET files 0 first)
foreach(name IN LISTS files)
  execute_process(COMMAND "${SCANSHADE}" render --input "${MESHES}/${name}" --size 64x64
    -o "${OUTPUT_DIR}/${name}.png" RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0 OR NOT out MATCHES ", 2 triangles,")
    message(FATAL_ERROR "${name}: status ${status}, expected 2 triangles rendered\n${out}${err}")
  endif()
  execute_process(COMMAND "${SCANSHADE}" compare "${OUTPUT_DIR}/${name}.png"
    "${OUTPUT_DIR}/${first}.png" --exact RESULT_VARIABLE status OUTPUT_VARIABLE out)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${name} renders differently from ${first}: ${out}")
  endif()
  message(STATUS "${name}: read and rendered as ${first}")
endforeach()
