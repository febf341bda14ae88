# The rooms of docs/architecture.md, each a library. gimbal_room(<target> <room>...) makes a
# target's headers includable as "<room>/name.hpp" through a folder of the build's own that
# holds only a link to that room's source folder. Headers are found through the include
# folders of the libraries a target links and of nothing else, so a file that includes a room
# its library does not link (an upward include) does not compile.
function(gimbal_room target)
  foreach(room ${ARGN})
    if(room STREQUAL "core")
      set(source ${PROJECT_SOURCE_DIR}/core)
    else()
      set(source ${PROJECT_SOURCE_DIR}/app/${room})
    endif()
    set(root ${PROJECT_BINARY_DIR}/rooms/${room})
    if(NOT EXISTS ${root}/${room})
      file(MAKE_DIRECTORY ${root})
      file(CREATE_LINK ${source} ${root}/${room} SYMBOLIC)
    endif()
    get_target_property(type ${target} TYPE)
    if(type STREQUAL "EXECUTABLE")
      target_include_directories(${target} PRIVATE ${root})
    else()
      target_include_directories(${target} PUBLIC ${root})
    endif()
  endforeach()
endfunction()
