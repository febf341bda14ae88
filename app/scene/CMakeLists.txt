# What the renderer draws, as plain CPU data: the scene types, meshes, models and the
# helpers the labs' scene builders share. Knows nothing of the state or the labs.
add_library(gimbal_scene STATIC meshes.cpp biplane_parts.cpp models.cpp draw.cpp euler_gimbal.cpp euler_axis.cpp framing.cpp turns_overlay.cpp
                               high_contrast.cpp spacecraft.cpp)
gimbal_room(gimbal_scene scene)
target_link_libraries(gimbal_scene PUBLIC gimbal_core gimbal_text Eigen3::Eigen)
