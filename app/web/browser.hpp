// What the page does for the app where the desktop would use files and the clipboard:
// downloads, uploads, links and messages (the JavaScript is browser.cpp's and index.html's).
#pragma once

#include <string>

#include "render/image.hpp"

namespace gimbal::web {

// The URL's fragment (after '#'), as the page was opened.
std::string pageFragment();
// Whether the main pointer is a finger (a tablet, a phone): the controls are made larger.
bool coarsePointer();
// Offers `text` as a download named `name`.
void downloadText(const std::string& name, const std::string& text);
// Offers `bytes` of the MIME type `type` as a download named `name`.
void downloadBytes(const std::string& name, const std::string& bytes, const char* type);
// Offers the image as a PNG download named `name` (the browser encodes it).
void downloadPng(const std::string& name, const render::Image& image);
// Puts the page's address with this fragment in the address bar and on the clipboard, and
// keeps it as gimbalLab.link for the page's tests.
void shareLink(const std::string& fragment);
// Opens the browser's file picker; the chosen file's text comes back through the exported
// gimbal_lab_load_state, or gimbal_lab_load_lessons for a .toml (web_main.cpp).
void chooseStateFile();
// Fetches the lesson file at `url` (relative to the page, on the page's own site); its text
// comes back through gimbal_lab_load_lessons, or a message in the page says why not.
void fetchLessons(const std::string& url);
// A line in the page's message box, over the canvas: the app's notices are in the scene, but
// a message about the link itself must be readable by a test too.
void pageMessage(const std::string& text);
// The panels' widget rectangles, "name x y width height" a line (window coordinates, which
// are canvas pixels), as gimbalLab.widgets: the page's tests find the controls by them.
void publishWidgetRects(const std::string& lines);
// The app's last message (shown in the scene for a few seconds), as gimbalLab.status.
void publishStatus(const std::string& message);
// The page's live region (#spoken, aria-live="polite") says `summary`, which a screen reader
// then reads out; gimbalLab.spoken has it for the tests.
void announce(const std::string& summary);
// Called after each drawn frame: gimbalLab.frames counts them, so a test waits for drawing.
void frameDrawn();

}  // namespace gimbal::web
