# Host side: plant simulator, scenario files, runners and apps.
foreach(_dir plant sim scenario check io bus emu sweep tune apps)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_dir}/CMakeLists.txt)
    add_subdirectory(${_dir})
  endif()
endforeach()
