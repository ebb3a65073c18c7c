#pragma once
// Where a use case writes its text: standard output, a file written atomically, a test's buffer.
#include <string>
#include <string_view>
#include <utility>

namespace dutycycle {

class TextSink {
 public:
  virtual ~TextSink() = default;
  virtual void write(std::string_view text) = 0;
  /// Makes what was written so far visible to the reader (a streaming filter answers each input
  /// line at once); a file written atomically shows nothing before it is committed.
  virtual void flush() = 0;
};

/// A sink whose first write is preceded by a prefix (a provenance, a CSV header): what goes out
/// with the first valid row, so that an input refused before it leaves the output empty.
/// finish() writes the prefix alone when no row came (a filter given only a header).
class PrefixedSink : public TextSink {
 public:
  PrefixedSink(TextSink& out, std::string prefix) : out_(out), prefix_(std::move(prefix)) {}
  void write(std::string_view text) override {
    if (!started_) out_.write(prefix_);
    started_ = true;
    out_.write(text);
  }
  void flush() override { out_.flush(); }
  void finish() {
    if (!started_) out_.write(prefix_);
    started_ = true;
  }

 private:
  TextSink& out_;
  std::string prefix_;
  bool started_ = false;
};

}  // namespace dutycycle
