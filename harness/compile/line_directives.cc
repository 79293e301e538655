#include "harness/compile/line_directives.h"

#include <cstddef>

namespace shadecheck {
namespace {

// Reads `text` as the GLSL preprocessor does, far enough to find directives: comments count as
// white space and a backslash before a newline joins two lines.
class Scanner {
 public:
  explicit Scanner(std::string& text) : text_(text) {}

  void BlankLineDirectives() {
    while (at_ < text_.size()) {
      const std::size_t line_start = at_;
      SkipSpaceAndComments();
      if (Peek() == '#') {
        ++at_;
        SkipSpaceAndComments();
        if (ReadIdentifier() == "line") {
          SkipToLineEnd();
          Blank(line_start, at_);
          continue;
        }
      }
      SkipToLineEnd();
    }
  }

 private:
  // The character at the cursor after line continuations; '\0' at the end.
  char Peek() {
    SkipContinuations();
    return at_ < text_.size() ? text_[at_] : '\0';
  }

  void SkipContinuations() {
    while (at_ + 1 < text_.size() && text_[at_] == '\\' &&
           (text_[at_ + 1] == '\n' ||
            (text_[at_ + 1] == '\r' && at_ + 2 < text_.size() && text_[at_ + 2] == '\n'))) {
      at_ += text_[at_ + 1] == '\n' ? 2 : 3;
    }
  }

  char PeekNext() {
    SkipContinuations();
    const std::size_t saved = at_;
    ++at_;
    const char next = Peek();
    at_ = saved;
    return next;
  }

  // White space other than newlines, and comments (a block comment may span lines).
  void SkipSpaceAndComments() {
    while (true) {
      const char c = Peek();
      if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
        ++at_;
      } else if (c == '/' && PeekNext() == '*') {
        at_ += 2;
        while (at_ < text_.size() && !(Peek() == '*' && PeekNext() == '/')) ++at_;
        if (at_ < text_.size()) {  // past the '*', then past the '/'
          ++at_;
          Peek();
          ++at_;
        }
      } else if (c == '/' && PeekNext() == '/') {
        while (at_ < text_.size() && Peek() != '\n') ++at_;
      } else {
        return;
      }
    }
  }

  std::string ReadIdentifier() {
    std::string name;
    while (true) {
      const char c = Peek();
      if (!(c == '_' || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
            (c >= '0' && c <= '9'))) {
        return name;
      }
      name += c;
      ++at_;
    }
  }

  // To just past the end of the logical line (its newline), comments included.
  void SkipToLineEnd() {
    while (at_ < text_.size()) {
      const char c = Peek();
      if (c == '\n') {
        ++at_;
        return;
      }
      if (c == '/' && PeekNext() == '*') {
        SkipSpaceAndComments();
        continue;
      }
      if (at_ >= text_.size()) return;  // a continuation ended the text
      ++at_;                            // any other character, a NUL byte included
    }
  }

  // Spaces over [begin, end), newlines kept so that every later line keeps its number.
  void Blank(std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end && i < text_.size(); ++i) {
      if (text_[i] != '\n') text_[i] = ' ';
    }
  }

  std::string& text_;
  std::size_t at_ = 0;
};

}  // namespace

std::string WithoutLineDirectives(std::string_view source) {
  std::string text(source);
  Scanner(text).BlankLineDirectives();
  return text;
}

}  // namespace shadecheck
