#include "core/xml_scan.hpp"

#include <cstring>

#include "acyclic/core/error.hpp"

namespace acyclic {
namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
bool isNameChar(char c) { return !isSpace(c) && c != '/' && c != '>' && c != '=' && c != '<' && c != '"' && c != '\''; }

class Scanner {
 public:
  Scanner(const std::string& text, const std::string& file) : t_(text), file_(file) {}

  std::vector<XmlElement> run() {
    std::vector<XmlElement> out;
    std::vector<int> open;  // indices of the elements not yet closed
    int roots = 0;
    while (i_ < t_.size()) {
      if (t_[i_] != '<') {
        if (open.empty() && !isSpace(t_[i_])) fail("text outside the root element");
        advance(1);
        continue;
      }
      if (starts("<!--")) {
        skipPast("-->", "unterminated comment");
      } else if (starts("<![CDATA[")) {
        if (open.empty()) fail("CDATA outside the root element");
        skipPast("]]>", "unterminated CDATA section");
      } else if (starts("<?")) {
        skipPast("?>", "unterminated processing instruction");
      } else if (starts("<!")) {
        if (!out.empty()) fail("a declaration after the root element started");
        skipPast(">", "unterminated declaration");
      } else if (starts("</")) {
        advance(2);
        const std::string name = readName();
        skipSpace();
        expect('>');
        if (open.empty()) fail("closing tag </" + name + "> without an opening tag");
        const XmlElement& top = out[static_cast<std::size_t>(open.back())];
        if (top.name != name)
          fail("closing tag </" + name + "> does not match <" + top.name + "> of line " + std::to_string(top.line));
        open.pop_back();
      } else {
        advance(1);
        XmlElement e;
        e.line = line_;
        e.name = readName();
        e.parent = open.empty() ? -1 : open.back();
        if (open.empty() && ++roots > 1) fail("a second root element <" + e.name + ">");
        bool selfClosing = false;
        for (;;) {
          skipSpace();
          if (i_ >= t_.size()) fail("unterminated tag <" + e.name + ">");
          if (starts("/>")) {
            advance(2);
            selfClosing = true;
            break;
          }
          if (t_[i_] == '>') {
            advance(1);
            break;
          }
          const std::string key = readName();
          skipSpace();
          expect('=');
          skipSpace();
          if (i_ >= t_.size() || (t_[i_] != '"' && t_[i_] != '\''))
            fail("attribute '" + key + "' of <" + e.name + ">: expected a quoted value");
          const char quote = t_[i_];
          advance(1);
          const std::size_t end = t_.find(quote, i_);
          if (end == std::string::npos) fail("attribute '" + key + "' of <" + e.name + ">: unterminated value");
          if (e.attribute(key)) fail("attribute '" + key + "' given twice in <" + e.name + ">");
          std::string value = t_.substr(i_, end - i_);
          if (value.find('<') != std::string::npos) fail("attribute '" + key + "' of <" + e.name + ">: '<' in a value");
          advance(end + 1 - i_);
          e.attributes.emplace_back(key, decode(value));
        }
        out.push_back(std::move(e));
        if (!selfClosing) open.push_back(static_cast<int>(out.size()) - 1);
      }
    }
    if (!open.empty()) {
      const XmlElement& top = out[static_cast<std::size_t>(open.back())];
      fail("element <" + top.name + "> of line " + std::to_string(top.line) + " is not closed", top.line);
    }
    if (out.empty()) fail("no element");
    return out;
  }

 private:
  [[noreturn]] void fail(const std::string& why, int line = -1) const {
    throw InputError(file_, "line " + std::to_string(line < 0 ? line_ : line), "malformed XML: " + why);
  }
  bool starts(const char* s) const { return t_.compare(i_, std::strlen(s), s) == 0; }
  void advance(std::size_t n) {
    for (std::size_t k = 0; k < n && i_ < t_.size(); ++k, ++i_)
      if (t_[i_] == '\n') ++line_;
  }
  void skipSpace() {
    while (i_ < t_.size() && isSpace(t_[i_])) advance(1);
  }
  void skipPast(const char* end, const char* why) {
    const std::size_t at = t_.find(end, i_);
    if (at == std::string::npos) fail(why);
    advance(at + std::strlen(end) - i_);
  }
  void expect(char c) {
    if (i_ >= t_.size() || t_[i_] != c) fail(std::string("expected '") + c + "'");
    advance(1);
  }
  std::string readName() {
    const std::size_t start = i_;
    while (i_ < t_.size() && isNameChar(t_[i_])) ++i_;
    if (i_ == start) fail("expected a name");
    return t_.substr(start, i_ - start);
  }
  std::string decode(const std::string& v) const {
    if (v.find('&') == std::string::npos) return v;
    static const std::pair<const char*, char> entities[] = {
        {"&lt;", '<'}, {"&gt;", '>'}, {"&amp;", '&'}, {"&quot;", '"'}, {"&apos;", '\''}};
    std::string out;
    for (std::size_t k = 0; k < v.size();) {
      if (v[k] != '&') {
        out += v[k++];
        continue;
      }
      bool known = false;
      for (const auto& [name, c] : entities)
        if (v.compare(k, std::strlen(name), name) == 0) {
          out += c;
          k += std::strlen(name);
          known = true;
          break;
        }
      if (!known) fail("unknown entity in attribute value '" + v.substr(0, 60) + "'");
    }
    return out;
  }

  const std::string& t_;
  const std::string& file_;
  std::size_t i_ = 0;
  int line_ = 1;
};

}  // namespace

std::vector<XmlElement> scanXml(const std::string& text, const std::string& file) { return Scanner(text, file).run(); }

}  // namespace acyclic
