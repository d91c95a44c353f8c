# ParaView.* tests: pvbatch scripts that load the plugin (LoadPlugin, PV_PLUGIN_PATH), MPI runs,
# a render-view screenshot against a baseline and the real paraview GUI under Xvfb.
find_program(SCANSHADE_PVBATCH pvbatch HINTS "${ParaView_PREFIX_PATH}/bin" /usr/bin)
find_program(SCANSHADE_PARAVIEW paraview HINTS "${ParaView_PREFIX_PATH}/bin" /usr/bin)
find_program(SCANSHADE_PVPYTHON pvpython HINTS "${ParaView_PREFIX_PATH}/bin" /usr/bin)
find_program(SCANSHADE_PVSERVER pvserver HINTS "${ParaView_PREFIX_PATH}/bin" /usr/bin)
find_program(SCANSHADE_XVFB_RUN xvfb-run)
find_program(SCANSHADE_MPIEXEC NAMES mpiexec mpirun)
if(NOT SCANSHADE_PVBATCH)
  message(STATUS "ScanShade: pvbatch not found, no ParaView.* tests")
  return()
endif()

set(plugin_file "${SCANSHADE_PLUGIN_BUILD_DIR}/ScanShade.so")
set(scripts "${CMAKE_CURRENT_SOURCE_DIR}/Python")
set(out "${CMAKE_CURRENT_BINARY_DIR}/Output")
file(MAKE_DIRECTORY "${out}")
# The Python package makes the client-side objects wrapped vtkScanlineShade instances.
set(test_env
  "PYTHONPATH=${CMAKE_BINARY_DIR}/${SCANSHADE_PYTHON_DESTINATION}"
  "OMPI_ALLOW_RUN_AS_ROOT=1" "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1" "OMPI_MCA_rmaps_base_oversubscribe=1")

add_test(NAME ParaView.Filters
  COMMAND "${SCANSHADE_PVBATCH}" "${scripts}/TestFilters.py" "${plugin_file}")

# PV_PLUGIN_PATH auto-loading (no LoadPlugin call in the script).
add_test(NAME ParaView.AutoLoad
  COMMAND "${SCANSHADE_PVBATCH}" "${scripts}/TestAutoLoad.py")
set_tests_properties(ParaView.AutoLoad PROPERTIES
  ENVIRONMENT "PV_PLUGIN_PATH=${SCANSHADE_PLUGIN_BUILD_DIR}")

if(SCANSHADE_XVFB_RUN)
  add_test(NAME ParaView.RenderView
    COMMAND "${SCANSHADE_XVFB_TEST}" -s "-screen 0 1280x1024x24"
            "${SCANSHADE_PVBATCH}" "${scripts}/TestRenderView.py" "${plugin_file}"
            "$<TARGET_FILE:scanshade>"
            "${CMAKE_CURRENT_SOURCE_DIR}/Data/Baseline/RenderViewScanlineSurface.png" "${out}")
  set_tests_properties(ParaView.RenderView PROPERTIES LABELS "baseline")

  if(SCANSHADE_PARAVIEW)
    add_test(NAME ParaView.GUI
      COMMAND "${SCANSHADE_XVFB_TEST}" -s "-screen 0 1280x800x24"
        sh "${CMAKE_CURRENT_SOURCE_DIR}/RunGui.sh" "${SCANSHADE_PARAVIEW}" "${SCANSHADE_PVPYTHON}"
        "${scripts}/GuiScript.py" "${scripts}/GrabScreen.py" "${SCANSHADE_PLUGIN_BUILD_DIR}"
        "${out}/gui")
    set_tests_properties(ParaView.GUI PROPERTIES TIMEOUT 150)
  endif()

  # Client-server: pvpython connected to a pvserver, against the built-in session.
  if(SCANSHADE_PVSERVER AND SCANSHADE_PVPYTHON)
    add_test(NAME ParaView.ClientServer
      COMMAND "${SCANSHADE_XVFB_TEST}" -s "-screen 0 1280x1024x24"
        sh "${CMAKE_CURRENT_SOURCE_DIR}/RunClientServer.sh" "${SCANSHADE_PVSERVER}"
        "${SCANSHADE_PVPYTHON}" "${SCANSHADE_PVBATCH}" "${scripts}/TestClientServer.py"
        "${plugin_file}" "$<TARGET_FILE:scanshade>" "${out}/client-server")
    set_tests_properties(ParaView.ClientServer PROPERTIES TIMEOUT 180)
  endif()
endif()

if(SCANSHADE_MPIEXEC)
  foreach(ranks 2 3)
    add_test(NAME ParaView.MPI.Ranks${ranks}
      COMMAND "${CMAKE_COMMAND}"
        "-DMPIEXEC=${SCANSHADE_MPIEXEC}" "-DPVBATCH=${SCANSHADE_PVBATCH}"
        "-DSCRIPT=${scripts}/TestMPIShade.py" "-DPLUGIN=${plugin_file}"
        "-DSCANSHADE=$<TARGET_FILE:scanshade>" "-DOUT=${out}/mpi${ranks}" "-DRANKS=${ranks}"
        # Averaged normals over one level of ghost cells are the 1-rank ones, in the filter
        # (ghosts-*) or from Boundary-Aware Normals (normals-*); without ghosts, seams.
        -DEXT=vti
        "-DSAME=flat,gouraud,phong,ghosts-gouraud,ghosts-phong,normals-gouraud,normals-phong"
        -DDIFFERENT=seams-gouraud,seams-phong
        -P "${CMAKE_CURRENT_SOURCE_DIR}/RunMPICompare.cmake")
    set_tests_properties(ParaView.MPI.Ranks${ranks} PROPERTIES PROCESSORS 2 TIMEOUT 180)
  endforeach()
  if(SCANSHADE_XVFB_RUN)
    add_test(NAME ParaView.MPI.View
      COMMAND "${SCANSHADE_XVFB_TEST}" -s "-screen 0 1280x1024x24"
        "${CMAKE_COMMAND}"
        "-DMPIEXEC=${SCANSHADE_MPIEXEC}" "-DPVBATCH=${SCANSHADE_PVBATCH}"
        "-DSCRIPT=${scripts}/TestMPIView.py" "-DPLUGIN=${plugin_file}"
        "-DSCANSHADE=$<TARGET_FILE:scanshade>" "-DOUT=${out}/mpi-view" -DRANKS=2
        # Normals averaged upstream over the ghost cells match; the mapper's own show seams.
        -DEXT=png -DSAME=upstream -DDIFFERENT=mapper
        -P "${CMAKE_CURRENT_SOURCE_DIR}/RunMPICompare.cmake")
    set_tests_properties(ParaView.MPI.View PROPERTIES PROCESSORS 2 TIMEOUT 180)
  endif()
endif()

# `cmake --install` puts the plugin in <prefix>/<libdir>/paraview-5.11/plugins/ScanShade and it
# loads from there (its RPATH finds libScanShadeFilters in <prefix>/<libdir>).
add_test(NAME ParaView.Install
  COMMAND "${CMAKE_COMMAND}" "-DBUILD=${CMAKE_BINARY_DIR}" "-DPREFIX=${out}/prefix"
    "-DPVBATCH=${SCANSHADE_PVBATCH}" "-DSCRIPT=${scripts}/TestAutoLoad.py"
    "-DPLUGIN_SUBDIR=${CMAKE_INSTALL_LIBDIR}/${scanshade_plugin_subdir}/ScanShade"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/RunInstall.cmake")

foreach(test ParaView.RenderView ParaView.GUI ParaView.ClientServer ParaView.MPI.View)
  if(TEST ${test})
    set_property(TEST ${test} PROPERTY RESOURCE_LOCK xvfb) # one xvfb-run -a at a time
  endif()
endforeach()
foreach(test ParaView.Filters ParaView.AutoLoad ParaView.RenderView ParaView.GUI
    ParaView.ClientServer ParaView.MPI.View ParaView.MPI.Ranks2 ParaView.MPI.Ranks3 ParaView.Install)
  if(TEST ${test})
    set_property(TEST ${test} APPEND PROPERTY ENVIRONMENT ${test_env})
    set_property(TEST ${test} APPEND PROPERTY LABELS "paraview")
  endif()
endforeach()
