# Adds the GRANULAR-LIQUID sources to an existing `lammps` target.
# Shared by the superbuild and by the hook for users' own LAMMPS builds.
function(granliq_add_package_sources target pkg_dir)
  file(GLOB _granliq_sources CONFIGURE_DEPENDS ${pkg_dir}/[^.]*.cpp)
  target_sources(${target} PRIVATE ${_granliq_sources})
  get_filename_component(_granliq_parent ${pkg_dir} DIRECTORY)
  # the parent folder is needed by the packages_*.h headers LAMMPS generates
  target_include_directories(${target} PRIVATE ${pkg_dir} ${_granliq_parent})
endfunction()
