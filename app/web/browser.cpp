#include "web/browser.hpp"

#include <emscripten.h>

#include <cstdlib>

// clang-format off
EM_JS(char*, js_page_fragment, (), {
  const fragment = location.hash.replace(/^#/, "");
  try {
    return allocateUTF8(decodeURIComponent(fragment));
  } catch (e) {  // a stray '%': the text as it is, for the app to reject
    return allocateUTF8(fragment);
  }
});

EM_JS(int, js_coarse_pointer, (), { return matchMedia("(pointer: coarse)").matches ? 1 : 0; });

EM_JS(void, js_download, (const char* name, const void* data, int size, const char* type), {
  const bytes = HEAPU8.slice(data, data + size);
  gimbalLabPage.download(UTF8ToString(name), new Blob([bytes], {type: UTF8ToString(type)}));
});

EM_JS(void, js_download_png, (const char* name, const void* rgba, int width, int height), {
  const canvas = document.createElement("canvas");
  canvas.width = width;
  canvas.height = height;
  const pixels = new ImageData(new Uint8ClampedArray(HEAPU8.slice(rgba, rgba + width * height * 4)),
                               width, height);
  canvas.getContext("2d").putImageData(pixels, 0, 0);
  const fileName = UTF8ToString(name);
  canvas.toBlob(function(blob) { gimbalLabPage.download(fileName, blob); }, "image/png");
});

EM_JS(void, js_share_link, (const char* fragment), {
  gimbalLabPage.shareLink(UTF8ToString(fragment));
});

EM_JS(void, js_choose_state_file, (), { gimbalLabPage.chooseStateFile(); });

EM_JS(void, js_fetch_lessons, (const char* url), { gimbalLabPage.fetchLessons(UTF8ToString(url)); });

EM_JS(void, js_page_message, (const char* text), { gimbalLabPage.message(UTF8ToString(text)); });

EM_JS(void, js_publish_widget_rects, (const char* lines), {
  const widgets = {};
  for (const line of UTF8ToString(lines).split("\n")) {
    const words = line.split(" ");
    if (words.length < 5) continue;
    const [x, y, width, height] = words.slice(-4).map(Number);
    widgets[words.slice(0, -4).join(" ")] = {x: x, y: y, width: width, height: height};
  }
  gimbalLab.widgets = widgets;
});

EM_JS(void, js_publish_status, (const char* message), {
  gimbalLab.status = UTF8ToString(message);
});

EM_JS(void, js_announce, (const char* summary), {
  gimbalLab.spoken = UTF8ToString(summary);
  document.getElementById("spoken").textContent = gimbalLab.spoken;
});

EM_JS(void, js_frame_drawn, (), { gimbalLab.frames += 1; });
// clang-format on

namespace gimbal::web {

std::string pageFragment() {
  char* text = js_page_fragment();
  std::string fragment(text);
  std::free(text);
  return fragment;
}

bool coarsePointer() { return js_coarse_pointer() != 0; }

void downloadText(const std::string& name, const std::string& text) {
  downloadBytes(name, text, "application/json");
}

void downloadBytes(const std::string& name, const std::string& bytes, const char* type) {
  js_download(name.c_str(), bytes.data(), static_cast<int>(bytes.size()), type);
}

void downloadPng(const std::string& name, const render::Image& image) {
  js_download_png(name.c_str(), image.rgba.data(), image.width, image.height);
}

void shareLink(const std::string& fragment) { js_share_link(fragment.c_str()); }

void chooseStateFile() { js_choose_state_file(); }

void fetchLessons(const std::string& url) { js_fetch_lessons(url.c_str()); }

void pageMessage(const std::string& text) { js_page_message(text.c_str()); }

void publishWidgetRects(const std::string& lines) { js_publish_widget_rects(lines.c_str()); }

void publishStatus(const std::string& message) { js_publish_status(message.c_str()); }

void announce(const std::string& summary) { js_announce(summary.c_str()); }

void frameDrawn() { js_frame_drawn(); }

}  // namespace gimbal::web
