# ImGui widgets, the plot and the theme shared by every lab's panels: plain ImGui calls, no state.
add_library(gimbal_ui STATIC widgets.cpp theme.cpp plot.cpp sequence_picker.cpp)
gimbal_room(gimbal_ui ui)
target_link_libraries(gimbal_ui PUBLIC gimbal_core gimbal_imgui gimbal_text)
