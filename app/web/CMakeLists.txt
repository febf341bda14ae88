# The browser's page: the window app (app/window) on a WebGL2 canvas, with the browser's
# host and session files (app/web). Everything the page needs lands in site/, which any
# static file server can host.
set(SITE_DIR ${PROJECT_BINARY_DIR}/site)
set(FONT /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf)  # render::fontSearchPath()'s system font
# The page carries only the Unicode blocks that hold every glyph the overlay's atlas asks
# for (render/overlay.cpp: Latin-1, Latin Extended-A, Greek, the symbols of kExtraGlyphs),
# and no hinting instructions, which ImGui's rasterizer (stb_truetype) never runs: 103 KB
# of DejaVu Sans's 757 KB. The page's goldens catch a glyph left out. fontTools is Debian's
# python3-fonttools.
set(PAGE_FONT ${PROJECT_BINARY_DIR}/DejaVuSans-page.ttf)
add_custom_command(OUTPUT ${PAGE_FONT}
  COMMAND /usr/bin/python3 -m fontTools.subset ${FONT}
          "--unicodes=U+0020-007E,U+00A0-017F,U+0300-036F,U+0370-03FF,U+1D00-1D7F,U+2000-206F,U+2070-209F,U+2190-21FF,U+2200-22FF"
          --drop-tables+=FFTM --no-hinting --output-file=${PAGE_FONT}
  DEPENDS ${FONT}
  COMMENT "Subsetting the page's font")
add_custom_target(page-font DEPENDS ${PAGE_FONT})
add_executable(gimbal-lab
  web_main.cpp
  browser.cpp
  browser_host.cpp
  session_files_web.cpp)
gimbal_room(gimbal-lab web)
target_link_libraries(gimbal-lab PRIVATE gimbal_window gimbal_core gimbal_labs gimbal_render
                                         gimbal_scene gimbal_ui gimbal_files gimbal_text
                                         nlohmann_json::nlohmann_json)
# The font is packed at the path the overlay opens; the heap grows with the canvas. The
# page runs in a browser only (ENVIRONMENT=web drops the loader's Node.js and worker paths),
# and -Oz is for wasm-opt at link (the objects stay -O3): 12 KiB less gzip'd WebAssembly.
target_link_options(gimbal-lab PRIVATE
  -sUSE_GLFW=3 -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2 -sALLOW_MEMORY_GROWTH=1 -sENVIRONMENT=web -Oz
  -sEXPORTED_FUNCTIONS=_main,_free,_gimbal_lab_load_state,_gimbal_lab_load_lessons,_gimbal_lab_state_json,_gimbal_lab_idle,_gimbal_lab_time_frames
  -sEXPORTED_RUNTIME_METHODS=ccall,UTF8ToString
  --preload-file ${PAGE_FONT}@${FONT})
set_target_properties(gimbal-lab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${SITE_DIR} SUFFIX .js
                                            LINK_DEPENDS ${PAGE_FONT})
add_dependencies(gimbal-lab page-font)
# Emscripten's own HTML output fails in 3.1.6 (docs/web.md), so the page is ours.
add_custom_command(OUTPUT ${SITE_DIR}/index.html
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/index.html ${SITE_DIR}/index.html
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/index.html)
add_custom_target(web-page ALL DEPENDS ${SITE_DIR}/index.html)

# The one file, build-web/gimbal-lab.html: the site inside its page (single_file.py).
add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/gimbal-lab.html
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/single_file.py ${SITE_DIR}
          ${PROJECT_BINARY_DIR}/gimbal-lab.html
  DEPENDS gimbal-lab ${SITE_DIR}/index.html ${CMAKE_CURRENT_SOURCE_DIR}/single_file.py)
add_custom_target(web-single-file ALL DEPENDS ${PROJECT_BINARY_DIR}/gimbal-lab.html)
