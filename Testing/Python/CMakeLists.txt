# pvpython / pvbatch tests of the filter, the Python module and the engines
# ParaView runs it in (serial, MPI, client-server).
# The programs of the ParaView the plugin is built against first (its
# prefix holds lib/cmake/paraview-5.11), then the PATH.
get_filename_component(gve_paraview_prefix "${ParaView_DIR}/../../.." ABSOLUTE)
find_program(GVE_PVPYTHON pvpython HINTS "${gve_paraview_prefix}/bin" REQUIRED)
find_program(GVE_PVBATCH pvbatch HINTS "${gve_paraview_prefix}/bin" REQUIRED)
find_program(GVE_PVSERVER pvserver HINTS "${gve_paraview_prefix}/bin" REQUIRED)
find_program(GVE_MPIEXEC mpiexec REQUIRED)
option(GVE_TEST_XVFB
  "Run the tests that render under Xvfb (a ParaView that renders through X, as Debian's); OFF for an offscreen ParaView (OSMesa, EGL), whose tests then need no X server"
  ON)
if (GVE_TEST_XVFB)
  find_program(GVE_XVFB_RUN xvfb-run REQUIRED)
endif ()

# Every test below reads only the Debian-packaged Cranium CT and volumes it
# generates, so a bare clone passes. The shared real volumes (a CI checkout
# has them beside it) add extra tests, registered only when they are there.
set(GVE_CRANIUM "/usr/share/doc/invesalius-examples/examples/Cranium.inv3" CACHE FILEPATH
  "The Debian-packaged real CT the tests use (package invesalius-examples)")
set(gve_shared_default "")
if (EXISTS "${PROJECT_SOURCE_DIR}/../shared/data/engine_ct.nhdr")
  get_filename_component(gve_shared_default "${PROJECT_SOURCE_DIR}/../shared/data" ABSOLUTE)
endif ()
set(GVE_DATA_DIR "${gve_shared_default}" CACHE PATH
  "Optional folder of extra real volumes (headsq_ct.nhdr, engine_ct.nhdr, ...) for extra tests")
set(gve_plugin_file "$<TARGET_FILE:GraphVolumeExplorer>")
set(gve_env
  "GVE_PLUGIN=${gve_plugin_file}"
  "GVE_DATA_DIR=${GVE_DATA_DIR}"
  "GVE_CRANIUM=${GVE_CRANIUM}"
  "GVE_BASELINES=${PROJECT_SOURCE_DIR}/Testing/Data/Baseline"
  "GVE_TEST_OUTPUT=${CMAKE_BINARY_DIR}/Testing/Temporary"
  "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}"
  "OMPI_ALLOW_RUN_AS_ROOT=1"
  "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
  "OMPI_MCA_rmaps_base_oversubscribe=1"
  "GVE_TEST_XVFB=$<BOOL:${GVE_TEST_XVFB}>")
# Under its own Xvfb, retried only when ParaView cannot connect to it.
set(gve_xvfb ${PROJECT_SOURCE_DIR}/Testing/run_with_xvfb.sh)

# Tests that render run under Xvfb (Debian's pvbatch aborts without X).
function (gve_add_python_test name)
  cmake_parse_arguments(arg "RENDER" "" "COMMAND" ${ARGN})
  set(command ${arg_COMMAND})
  if (arg_RENDER AND GVE_TEST_XVFB)
    set(command ${gve_xvfb} ${command})
  endif ()
  add_test(NAME "pv.${name}" COMMAND ${command})
  set_tests_properties("pv.${name}" PROPERTIES ENVIRONMENT "${gve_env}" TIMEOUT 600)
endfunction ()

gve_add_python_test(HistogramHierarchy
  COMMAND ${GVE_PVPYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/TestHistogramHierarchy.py)
gve_add_python_test(Reliability
  COMMAND ${GVE_PVPYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/TestReliability.py)
gve_add_python_test(MemoryLimits
  COMMAND ${GVE_PVPYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/TestMemoryLimits.py 12 ${GVE_PVPYTHON})
gve_add_python_test(MemoryLimitsMPI
  COMMAND ${GVE_PVPYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/TestMemoryLimitsMPI.py ${GVE_PVBATCH} ${GVE_MPIEXEC} 8)
gve_add_python_test(FirstPicture
  COMMAND ${GVE_PVPYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/TestFirstPicture.py)
gve_add_python_test(CarryOver
  COMMAND ${GVE_PVPYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/TestCarryOver.py)
# The same under MPI: the time steps are followed on every rank alike (the
# filter explores a grown copy of its piece, and a rank without voxels of a
# serial reader gets empty pieces: before, no rank followed time, and a
# MetaImage series hung at its second step).
gve_add_python_test(CarryOverMPI
  COMMAND ${GVE_MPIEXEC} -n 2 ${GVE_PVBATCH} --force-offscreen-rendering
          ${CMAKE_CURRENT_SOURCE_DIR}/TestCarryOver.py)
gve_add_python_test(CarryOverClientServerMPI
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_client_server.sh 2 ${CMAKE_CURRENT_SOURCE_DIR}/TestCarryOver.py)
gve_add_python_test(Statistics
  COMMAND ${GVE_PVPYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/TestStatistics.py)
gve_add_python_test(VoxelRegions
  COMMAND ${GVE_PVPYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/TestVoxelRegions.py)
gve_add_python_test(VoxelRegionsClientServer
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_client_server.sh 1 ${CMAKE_CURRENT_SOURCE_DIR}/TestVoxelRegions.py)
# Two server ranks: the InVesalius reader splits the Cranium over them, and
# components and refine merge the pieces (the same checks against numpy).
gve_add_python_test(VoxelRegionsClientServerMPI
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_client_server.sh 2 ${CMAKE_CURRENT_SOURCE_DIR}/TestVoxelRegions.py)
# Label maps placed as ITK (3D Slicer's reader) places their source: only
# with ITK (Testing/ITK), which builds the independent judge.
if (TARGET gve-itk-alignment)
  gve_add_python_test(Orientation
    COMMAND ${GVE_PVPYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/TestOrientation.py
            $<TARGET_FILE:gve-itk-alignment>)
  gve_add_python_test(OrientationClientServerMPI
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_client_server.sh 2
            ${CMAKE_CURRENT_SOURCE_DIR}/TestOrientation.py $<TARGET_FILE:gve-itk-alignment>)
endif ()
gve_add_python_test(Export
  COMMAND ${GVE_PVPYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/TestExport.py)
gve_add_python_test(ExportClientServerMPI
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_client_server.sh 2 ${CMAKE_CURRENT_SOURCE_DIR}/TestExport.py)

set(gve_parallel_dir "${CMAKE_BINARY_DIR}/Testing/Temporary/Parallel")
file(MAKE_DIRECTORY "${gve_parallel_dir}")
gve_add_python_test(ParallelReference
  COMMAND ${GVE_PVPYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/TestParallel.py reference ${gve_parallel_dir})
gve_add_python_test(Parallel
  COMMAND ${GVE_MPIEXEC} -n 2 ${GVE_PVBATCH} --force-offscreen-rendering
          ${CMAKE_CURRENT_SOURCE_DIR}/TestParallel.py compare ${gve_parallel_dir})
# Four ranks (two ranks a core here): pieces split along two axes, so the
# planes the ranks exchange meet at edges shared by up to four pieces.
gve_add_python_test(Parallel4
  COMMAND ${GVE_MPIEXEC} -n 4 ${GVE_PVBATCH} --force-offscreen-rendering
          ${CMAKE_CURRENT_SOURCE_DIR}/TestParallel.py compare ${gve_parallel_dir})
set_tests_properties(pv.ParallelReference PROPERTIES FIXTURES_SETUP gve_parallel)
set_tests_properties(pv.Parallel pv.Parallel4 PROPERTIES FIXTURES_REQUIRED gve_parallel)

if (GVE_DATA_DIR AND EXISTS "${GVE_DATA_DIR}/engine_ct.nhdr")
  # Extra: the shared engine and head CTs, serial against MPI.
  set(gve_shared_dir "${CMAKE_BINARY_DIR}/Testing/Temporary/ParallelShared")
  file(MAKE_DIRECTORY "${gve_shared_dir}")
  set(gve_shared_volumes "${GVE_DATA_DIR}/headsq_ct.nhdr" "${GVE_DATA_DIR}/engine_ct.nhdr")
  gve_add_python_test(Shared.ParallelReference
    COMMAND ${GVE_PVPYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/TestParallel.py reference ${gve_shared_dir}
            ${gve_shared_volumes})
  gve_add_python_test(Shared.Parallel
    COMMAND ${GVE_MPIEXEC} -n 2 ${GVE_PVBATCH} --force-offscreen-rendering
            ${CMAKE_CURRENT_SOURCE_DIR}/TestParallel.py compare ${gve_shared_dir} ${gve_shared_volumes})
  set_tests_properties(pv.Shared.ParallelReference PROPERTIES FIXTURES_SETUP gve_parallel_shared)
  set_tests_properties(pv.Shared.Parallel PROPERTIES FIXTURES_REQUIRED gve_parallel_shared)
endif ()

if (GVE_DATA_DIR AND EXISTS "${GVE_DATA_DIR}/headsq_ct.nhdr")
  # Extra: the Cranium's exploration carried to the shared head CT and back.
  gve_add_python_test(Shared.CarryOverCT
    COMMAND ${GVE_PVPYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/TestCarryOverCT.py)
endif ()

gve_add_python_test(ClientServer
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_client_server.sh 1 ${CMAKE_CURRENT_SOURCE_DIR}/TestClientServer.py)
gve_add_python_test(ClientServerMPI
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_client_server.sh 2 ${CMAKE_CURRENT_SOURCE_DIR}/TestClientServer.py)

gve_add_python_test(BadInput
  COMMAND ${GVE_PVPYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/TestBadInput.py)

gve_add_python_test(InputMessages
  COMMAND ${GVE_PVPYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/TestInputMessages.py)
set_property(TEST pv.InputMessages APPEND PROPERTY ENVIRONMENT "GVE_PVPYTHON=${GVE_PVPYTHON}")

gve_add_python_test(StateAndTrace
  COMMAND ${GVE_PVPYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/TestStateAndTrace.py)

gve_add_python_test(Rendering RENDER
  COMMAND ${GVE_PVBATCH} --force-offscreen-rendering ${CMAKE_CURRENT_SOURCE_DIR}/TestRendering.py)
# The same pictures rendered by a pvserver with 1 and 2 ranks.
gve_add_python_test(RenderingClientServer RENDER
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_client_server.sh 1 ${CMAKE_CURRENT_SOURCE_DIR}/TestRendering.py)
gve_add_python_test(RenderingClientServerMPI RENDER
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_client_server.sh 2 ${CMAKE_CURRENT_SOURCE_DIR}/TestRendering.py)

# Picking a region in the 3D view, serial and through a 2-rank pvserver.
gve_add_python_test(PickRegion RENDER
  COMMAND ${GVE_PVBATCH} --force-offscreen-rendering ${CMAKE_CURRENT_SOURCE_DIR}/TestPickRegion.py)
gve_add_python_test(PickRegionClientServerMPI RENDER
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_client_server.sh 2 ${CMAKE_CURRENT_SOURCE_DIR}/TestPickRegion.py)

# The README's Scripting example, as a reader runs it.
gve_add_python_test(ReadmeExample RENDER
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_readme_example.sh)
set_property(TEST pv.ReadmeExample APPEND PROPERTY ENVIRONMENT "GVE_BUILD=${CMAKE_BINARY_DIR}")

# The demo's launcher opens .vti files despite Debian 12's expat (shim).
gve_add_python_test(DemoVti
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_demo_vti.sh)
set_property(TEST pv.DemoVti APPEND PROPERTY ENVIRONMENT "GVE_BUILD=${CMAKE_BINARY_DIR}")
