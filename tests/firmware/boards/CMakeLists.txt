# Board code built for the host (the Linux board's libraries and skid-fw).
if(TARGET skid_config_file)
  add_subdirectory(linux)
endif()
