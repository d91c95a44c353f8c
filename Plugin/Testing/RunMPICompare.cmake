# ParaView.MPI.RanksN: Scanline Shade over N ranks equals 1 rank, bit for bit.
# -DMPIEXEC=... -DPVBATCH=... -DSCRIPT=... -DPLUGIN=... -DSCANSHADE=... -DOUT=... -DRANKS=N
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
foreach(ranks 1 ${RANKS})
  execute_process(
    COMMAND "${MPIEXEC}" --allow-run-as-root --oversubscribe -np ${ranks}
            "${PVBATCH}" "${SCRIPT}" "${PLUGIN}" "${OUT}" "ranks${ranks}"
    RESULT_VARIABLE result TIMEOUT 150)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "pvbatch on ${ranks} rank(s) failed: ${result}")
  endif()
endforeach()
# Averaged normals with one level of ghost cells are the 1-rank normals, in the filter
# (ghosts-<mode>) or from Boundary-Aware Normals (normals-<mode>).
foreach(mode flat gouraud phong ghosts-gouraud ghosts-phong normals-gouraud normals-phong)
  execute_process(
    COMMAND "${SCANSHADE}" compare --exact "${OUT}/ranks${RANKS}-${mode}.vti" "${OUT}/ranks1-${mode}.vti"
    RESULT_VARIABLE result)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "${mode}: the ${RANKS}-rank image differs from the 1-rank image")
  endif()
endforeach()
# Without ghost cells the seams show: the comparison above can tell.
foreach(mode seams-gouraud seams-phong)
  execute_process(
    COMMAND "${SCANSHADE}" compare --exact "${OUT}/ranks${RANKS}-${mode}.vti" "${OUT}/ranks1-${mode}.vti"
    RESULT_VARIABLE result OUTPUT_QUIET)
  if(NOT result EQUAL 1)
    message(FATAL_ERROR "${mode}: without ghost cells the ${RANKS}-rank image should differ")
  endif()
endforeach()
