// The lessons a command shows: the built-in chapters and a teacher's lesson files.
#pragma once

#include <string>
#include <vector>

#include "labs/lesson_file.hpp"

namespace gimbal::cli {

// The built-in chapters followed by `files`, or only `files`: what `window --lessons` shows.
// Every error of every file goes to stderr, one a line; then UsageError counts them.
std::vector<labs::LessonChapter> lessonChapters(const std::vector<std::string>& files,
                                                bool filesOnly);

}  // namespace gimbal::cli
