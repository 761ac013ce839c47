/// @file CaseError.cpp
#include "apps/case/CaseError.hpp"

#include <cstdio>
#include <utility>

namespace slamsph::app {
namespace {

std::string formatCaseError(const CaseErrorInfo& info) {
  std::string text = info.file;
  if (info.line > 0) {
    text += ':';
    text += std::to_string(info.line);
  }
  text += ": ";
  if (!info.key.empty()) text += "key '" + info.key + "': ";
  return text + info.message;
}

}  // namespace

CaseError::CaseError(CaseErrorInfo info)
    : std::runtime_error(formatCaseError(info)), info_(std::move(info)) {}

std::string shortNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

}  // namespace slamsph::app
