# The control panel (docs/control-panel.md). Its logic (the model of what the page shows, a
# fleet's too, the checks of what the page asks, the token) is free of the bus and of HTTP, so the unit tests
# use it directly (tests/unit/control_panel); the component wires it to the bus and to the
# HTTP server, and carries the page's files (web/) built in.
diddy_add_logic_library(control_panel_logic
  SOURCES
    access_token.cpp
    component_actions.cpp
    costmap_cells.cpp
    fleet_view.cpp
    lane_stations.cpp
    library_list.cpp
    message_json.cpp
    panel_model.cpp
    panel_requests.cpp
    panel_settings.cpp
    route_mirror.cpp
    sample_history.cpp
    world_map.cpp
    # The host's life-cycle table, compiled in (the host's library is not built for a .so),
    # so that the buttons follow the same rules as the host (component_actions.hpp).
    ${PROJECT_SOURCE_DIR}/core/host/lifecycle.cpp
  LIBRARIES diddy::sdk diddy::host_protocol diddy::map diddy::lanes nlohmann_json::nlohmann_json)
target_include_directories(control_panel_logic PRIVATE ${PROJECT_SOURCE_DIR}/core/host)

set(web_files index.html panel.css panel.js util.js dom.js token.js messages.js stream.js samples.js
  freshness.js arena.js trails.js arena-click.js route.js destination-form.js plots.js properties.js
  hosts.js install.js sections.js panel-info.js world-map.js obstacles.js obstacle-drop.js ranges.js
  planned-route.js fleet.js fleet-selection.js tasks.js)
list(TRANSFORM web_files PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/web/ OUTPUT_VARIABLE web_paths)
set(web_assets ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp)
list(JOIN web_files "," web_file_list)  # a ; would end the command in the shell
add_custom_command(
  OUTPUT ${web_assets}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${web_assets} -DDIRECTORY=${CMAKE_CURRENT_SOURCE_DIR}/web
          -DFILES=${web_file_list} -P ${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake
  DEPENDS ${web_paths} ${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake
  COMMENT "Embedding the control panel's page"
  VERBATIM)

diddy_add_component(control_panel
  SOURCES control_panel_component.cpp panel_server.cpp ${web_assets}
  LIBRARIES control_panel_logic CppHttplib::CppHttplib)
target_include_directories(control_panel PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
