# Hook that adds GRANULAR-LIQUID to a user's own LAMMPS CMake build, without touching the tree:
#
#   cmake -S /path/to/lammps/cmake -B build -D PKG_GRANULAR=on -D PKG_BPM=on \
#         -D CMAKE_PROJECT_lammps_INCLUDE=/path/to/lammps-package/cmake/GranularLiquid.cmake
#
# It runs right after project(lammps): it registers the package's styles (before LAMMPS
# writes its style headers) and defers adding the sources until the lammps target exists.
cmake_minimum_required(VERSION 3.20)
get_filename_component(GRANLIQ_PKG_DIR ${CMAKE_CURRENT_LIST_DIR}/../GRANULAR-LIQUID ABSOLUTE)
include(${CMAKE_CURRENT_SOURCE_DIR}/Modules/StyleHeaderUtils.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/GranularLiquidSources.cmake)

# the package derives from GRANULAR and integrates orientations with BPM's fix nve/bpm/sphere
set(PKG_GRANULAR ON CACHE BOOL "Build GRANULAR Package" FORCE)
set(PKG_BPM ON CACHE BOOL "Build BPM Package" FORCE)

RegisterStyles(${GRANLIQ_PKG_DIR})
RegisterPackages(${GRANLIQ_PKG_DIR})

function(_granliq_deferred_sources)
  granliq_add_package_sources(lammps ${GRANLIQ_PKG_DIR})
endfunction()
cmake_language(DEFER DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} CALL _granliq_deferred_sources)
