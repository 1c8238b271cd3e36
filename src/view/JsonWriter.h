#pragma once
// A minimal JSON writer for the page's header (settings, legends, the column
// directory): objects, arrays, strings, numbers. Safe to place inside an HTML
// <script> element: '<' and '>' are written as \u003c and \u003e, so no
// string (a file name, say) can close the element.

#include <cstdint>
#include <string>
#include <vector>

namespace cndt::view::detail {

class JsonWriter {
 public:
  JsonWriter& beginObject();
  JsonWriter& endObject();
  JsonWriter& beginArray();
  JsonWriter& endArray();
  /// The key of the next value in the current object.
  JsonWriter& key(const std::string& name);
  JsonWriter& value(const std::string& s);
  JsonWriter& value(const char* s) { return value(std::string(s)); }
  /// Shortest text that reads back as the same double; NaN and infinities as null.
  JsonWriter& value(double v);
  JsonWriter& value(float v) { return valueFloat(v); }
  JsonWriter& value(int v) { return valueInteger(v); }
  JsonWriter& value(unsigned v) { return valueInteger(v); }
  JsonWriter& value(long v) { return valueInteger(v); }
  JsonWriter& value(unsigned long v) { return valueInteger(static_cast<long long>(v)); }
  JsonWriter& value(long long v) { return valueInteger(v); }
  JsonWriter& value(bool b);
  template <typename T>
  JsonWriter& field(const std::string& name, const T& v) {
    key(name);
    return value(v);
  }
  template <typename T>
  JsonWriter& array(const std::vector<T>& values) {
    beginArray();
    for (const T& v : values) value(v);
    return endArray();
  }

  const std::string& text() const { return out_; }

 private:
  JsonWriter& valueInteger(long long v);
  JsonWriter& valueFloat(float v);
  void separate();
  std::string out_;
  std::vector<bool> first_;  // per open container: no element written yet
  bool after_key_ = false;
};

}  // namespace cndt::view::detail
