# The cndt command: one executable, git-style subcommands. Each
# subcommand is one file in cndt/commands/ that registers itself
# (cndt/Command.h); options shared between subcommands live in cndt/options/.
# `cndt map` reads logs (io), refines poses (registration) and writes
# trajectories (localization's TUM format): those three it cannot do without.
foreach(required io registration localization)
  if(NOT TARGET cndt_octomap_${required})
    message(STATUS "cndt command not built: it needs the ${required} module (CNDT_SKIP_MODULES contains it)")
    return()
  endif()
endforeach()

find_package(CLI11 CONFIG REQUIRED)

configure_file(cndt/Version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/cndt_tool/Version.h @ONLY)

add_executable(cndt
  cndt/main.cpp
  cndt/CommandRegistry.cpp
  cndt/Console.cpp
  cndt/Interrupt.cpp
  cndt/MapStatistics.cpp
  cndt/OutputPath.cpp
  cndt/Progress.cpp
  cndt/SettingsText.cpp
  cndt/StagedFolder.cpp
  cndt/options/ClusteringOptions.cpp
  cndt/options/FrameRange.cpp
  cndt/options/NumberChecks.cpp
  cndt/options/SensorModelOptions.cpp
  cndt/options/ThreadOptions.cpp
  # subcommands, one file each
  cndt/commands/MapCommand.cpp
  cndt/commands/ExportCommand.cpp
  cndt/commands/InfoCommand.cpp
  cndt/commands/LabelsCommand.cpp
)
target_include_directories(cndt PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/cndt
  ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(cndt PRIVATE cndt_octomap cndt_octomap_io cndt_octomap_registration cndt_octomap_localization
  CLI11::CLI11)
# Subcommands of the optional modules (each registers itself): built with
# their module, so a partial build (CNDT_SKIP_MODULES) still has a cndt.
foreach(pair sim:SimCommand eval:EvalCommand localization:LocalizeCommand view:ViewCommand)
  string(REPLACE ":" ";" pair "${pair}")
  list(GET pair 0 module)
  list(GET pair 1 command)
  if(TARGET cndt_octomap_${module})
    target_sources(cndt PRIVATE cndt/commands/${command}.cpp)
    target_link_libraries(cndt PRIVATE cndt_octomap_${module})
  endif()
endforeach()
# Scoring and cleaning by the final map: the eval module's classification.
if(TARGET cndt_octomap_eval)
  target_sources(cndt PRIVATE cndt/ScoreReport.cpp cndt/options/ClassifyOptions.cpp cndt/options/ScoringOptions.cpp
    cndt/commands/CleanCommand.cpp cndt/commands/ConvertCommand.cpp cndt/commands/EvalBenchmark.cpp)
endif()
cndt_set_warnings(cndt)
# The installed binary finds the libraries installed beside it.
set_target_properties(cndt PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS cndt RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
