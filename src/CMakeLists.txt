add_subdirectory(core)

# Modules beside the core, each its own target that takes the map by const
# reference or feeds it plain arrays; PCL appears only in io.
foreach(module io sim registration eval localization view)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt" AND NOT module IN_LIST CNDT_SKIP_MODULES)
    add_subdirectory(${module})
  endif()
endforeach()
