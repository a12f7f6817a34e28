lastmile_add_test(lastmile_bridge_core_tests
  SOURCES bridge_config_test.cpp feed_model_test.cpp console_protocol_test.cpp helm_mapper_test.cpp
          visual_model_test.cpp radar_display_model_test.cpp
  DEPS lastmile_bridge_core
  LABELS bridge)

# the console protocol through a real pseudo-terminal with the emulator
lastmile_add_test(lastmile_bridge_console_tests
  SOURCES console_pty_test.cpp
  DEPS lastmile_bridge_serial
  LABELS bridge)
target_compile_definitions(lastmile_bridge_console_tests PRIVATE
                           LASTMILE_CONSOLE_EMU_BINARY="$<TARGET_FILE:lastmile-console-emu>")
add_dependencies(lastmile_bridge_console_tests lastmile-console-emu)

if(LASTMILE_BUILD_BRIDGE)
  # lastmile-bridge under Xvfb: screenshots of known states, and end to end with the server
  lastmile_add_test(lastmile_bridge_visual_tests
    SOURCES bridge_screenshot_test.cpp bridge_panels_screenshot_test.cpp xvfb_display_test.cpp
    DEPS lastmile_world lastmile_bridge_core lastmile_bridge_osg nlohmann_json::nlohmann_json
    LABELS bridge)
  target_compile_definitions(lastmile_bridge_visual_tests PRIVATE
                             LASTMILE_BRIDGE_BINARY="$<TARGET_FILE:lastmile-bridge>")
  add_dependencies(lastmile_bridge_visual_tests lastmile-bridge)

  # the server binary is built by its own target; this test only runs it
  lastmile_add_test(lastmile_bridge_e2e_tests
    SOURCES bridge_e2e_test.cpp bridge_radar_e2e_test.cpp
    DEPS lastmile_bridge_net lastmile_world lastmile_bridge_osg
    LABELS bridge)
  target_compile_definitions(lastmile_bridge_e2e_tests PRIVATE
                             LASTMILE_BRIDGE_BINARY="$<TARGET_FILE:lastmile-bridge>"
                             LASTMILE_CONSOLE_EMU_BINARY="$<TARGET_FILE:lastmile-console-emu>"
                             LASTMILE_SERVER_BINARY="$<TARGET_FILE:lastmile-server>")
  add_dependencies(lastmile_bridge_e2e_tests lastmile-bridge lastmile-console-emu)
endif()
