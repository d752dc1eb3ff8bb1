# Videos, pictures, comparisons and the HTML report; reads run folders only (through eval/).
s2sim_library(replay
  SOURCES
    src/comparison_format.cpp
    src/paired_statistics.cpp
    src/replay_description.cpp
    src/replay_render.cpp
    src/report_html.cpp
    src/report_svg.cpp
    src/replay_selection.cpp
    src/replay_video.cpp
    src/run_comparison.cpp
    src/scene_groups.cpp
    src/scene_replay.cpp
  PUBLIC_DEPS s2sim_eval s2sim_sensors s2sim_scoring s2sim_scenarios s2sim_maps
  PRIVATE_DEPS ${OpenCV_LIBS} nlohmann_json::nlohmann_json)
s2sim_unity_build(s2sim_replay)
