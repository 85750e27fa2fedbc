// Helpers the tests share: scratch files, and catching tessera::Error messages.
#pragma once

#include <functional>
#include <string>

// A fresh, empty directory under the system's temporary directory, removed when the test binary
// exits.
std::string make_temp_dir();

// Writes `text` to a file called `name` in a fresh temporary directory; returns the file's path.
std::string write_temp_file(const std::string& name, const std::string& text);

// Writes `text` to `dir`/`name` (creating folders in `name` as needed); returns the path.
std::string write_file(const std::string& dir, const std::string& name, const std::string& text);

// Runs `f` and returns the message of the tessera::Error it throws. Records a test failure (and
// returns "") if it throws nothing or something else.
std::string error_message(const std::function<void()>& f);

// The path of a file in the source tree, from the repository root.
std::string source_path(const std::string& relative);
