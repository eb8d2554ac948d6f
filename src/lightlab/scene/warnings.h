// Warnings: what the scene module notices in an input that loads anyway (an OBJ's missing
// material library, say), for the program to show. The default prints each to stderr as
// "lightlab: warning: <message>"; a program with its own display (the studio) sets a handler.
#pragma once

#include <functional>
#include <string>

namespace lightlab {

using WarningHandler = std::function<void(const std::string& message)>;

/// Replaces the handler (nullptr: the default, stderr) and returns the one it replaces. Not
/// thread-safe: set it before loading.
WarningHandler setWarningHandler(WarningHandler handler);

/// Hands `message` (which names its file, and line where known) to the handler.
void warn(const std::string& message);

}  // namespace lightlab
