# ImGui widgets, the plot and the theme shared by every lab's panels: plain ImGui calls, no state.
add_library(gimbal_ui STATIC widgets.cpp theme.cpp plot.cpp sequence_picker.cpp)
target_include_directories(gimbal_ui PUBLIC ${PROJECT_SOURCE_DIR}/app)
target_link_libraries(gimbal_ui PUBLIC gimbal_core gimbal_imgui gimbal_text)
