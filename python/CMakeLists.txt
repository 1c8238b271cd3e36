# The Python module `cndt_octomap`: a package folder with the compiled
# bindings (_core), __init__.py, the type stubs and py.typed. In the build
# tree it lands in build/python/cndt_octomap/, so PYTHONPATH=build/python
# imports it without installing; `cmake --install` puts the same folder
# beside the library (lib/python3.X/dist-packages under the prefix).

# No LTO (NO_EXTRAS): it doubles the build time for glue code whose speed does
# not matter; the work is in the libraries.
pybind11_add_module(cndt_octomap_python MODULE NO_EXTRAS
  src/Module.cpp
  src/Arrays.cpp
  src/Errors.cpp
  src/Settings.cpp
  src/Tree.cpp
  src/Queries.cpp
  src/Readers.cpp
  src/Simulator.cpp
  src/Registration.cpp
  src/Export.cpp
  src/OccupancyGrid.cpp
)
target_link_libraries(cndt_octomap_python PRIVATE
  cndt_octomap cndt_octomap_io cndt_octomap_sim cndt_octomap_eval cndt_octomap_registration)
cndt_set_warnings(cndt_octomap_python)
target_compile_definitions(cndt_octomap_python PRIVATE CNDT_VERSION="${PROJECT_VERSION}")
set(CNDT_PYTHON_PACKAGE_DIR "${CMAKE_CURRENT_BINARY_DIR}/cndt_octomap")
set_target_properties(cndt_octomap_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY "${CNDT_PYTHON_PACKAGE_DIR}")

# The pure-Python part beside the extension, copied whenever it changes
# (building the module builds it too).
set(python_files __init__.py __init__.pyi py.typed)
set(copied_files "")
foreach(f ${python_files})
  add_custom_command(OUTPUT "${CNDT_PYTHON_PACKAGE_DIR}/${f}"
    COMMAND ${CMAKE_COMMAND} -E copy "${CMAKE_CURRENT_SOURCE_DIR}/cndt_octomap/${f}" "${CNDT_PYTHON_PACKAGE_DIR}/${f}"
    DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cndt_octomap/${f}")
  list(APPEND copied_files "${CNDT_PYTHON_PACKAGE_DIR}/${f}")
endforeach()
add_custom_target(cndt_octomap_python_files ALL DEPENDS ${copied_files})
add_dependencies(cndt_octomap_python cndt_octomap_python_files)

# Installed beside the library: PREFIX/lib/python3.X/dist-packages where the
# interpreter is Debian's (its sys.path holds that folder under /usr/local
# and /usr, so the default prefix needs no PYTHONPATH), site-packages for
# other builds of Python. The rpath points the extension at PREFIX/lib.
if(Python3_SITEARCH MATCHES "dist-packages")
  set(site_folder dist-packages)
else()
  set(site_folder site-packages)
endif()
set(CNDT_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/${site_folder}"
    CACHE STRING "Where `cmake --install` puts the cndt_octomap package, relative to the prefix")
file(RELATIVE_PATH rpath_to_lib "/${CNDT_PYTHON_INSTALL_DIR}/cndt_octomap" "/${CMAKE_INSTALL_LIBDIR}")
set_target_properties(cndt_octomap_python PROPERTIES INSTALL_RPATH "$ORIGIN/${rpath_to_lib}")
install(TARGETS cndt_octomap_python LIBRARY DESTINATION "${CNDT_PYTHON_INSTALL_DIR}/cndt_octomap")
foreach(f ${python_files})
  install(FILES "cndt_octomap/${f}" DESTINATION "${CNDT_PYTHON_INSTALL_DIR}/cndt_octomap")
endforeach()
