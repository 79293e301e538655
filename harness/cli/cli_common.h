// What the shadecheck subcommands share: how they report a bad input or a stopped session, the
// report folder's default and the help texts of their common options.
#pragma once

#include <iostream>
#include <iterator>
#include <string>
#include <vector>

#include "core/result.h"
#include "harness/render/renderer.h"
#include "harness/session/console.h"  // the exit codes
#include "harness/session/session.h"

namespace shadecheck {

/// Prints `error`'s message, which reads as a line of its own, to stderr; returns kExitBadInput.
/// The one way a subcommand reports a bad input.
inline int PrintError(const Error& error) {
  std::cerr << error.message << "\n";
  return kExitBadInput;
}

/// `error` as a line of its own: "error: " and its message, for the errors whose messages start
/// with no place or label of their own (the renderer's, a mutation check's).
inline Error Labelled(const Error& error) { return Error{"error: " + error.message}; }

/// Prints why `stop` ended a session to stderr; returns kExitInterrupted when interrupted, else
/// kExitBadInput.
inline int PrintStop(const SessionStop& stop) {
  std::cerr << stop.message << "\n";
  return stop.interrupted ? kExitInterrupted : kExitBadInput;
}

/// The report folder when no --report-dir is given, relative to the working directory
/// (docs/report.md).
inline constexpr const char* kDefaultReportDir = "shadecheck-report";

/// Help text of every subcommand's --report-dir option.
inline constexpr const char* kReportDirHelp = "Report folder (default: ./shadecheck-report)";

/// Help text of every subcommand's --renderer option.
inline constexpr const char* kRendererHelp =
    "GL back end: osmesa (default) or egl (Mesa's llvmpipe without OSMesa, docs/renderers.md)";

/// Help text of the --inline-images flag of every subcommand that writes a report folder.
inline constexpr const char* kInlineImagesHelp =
    "Embed the images in report.html (data: URIs), making it one self-contained file";

/// The values --renderer accepts.
inline std::vector<std::string> RendererNames() {
  return {std::begin(kRendererNames), std::end(kRendererNames)};
}

}  // namespace shadecheck
