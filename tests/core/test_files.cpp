// Input files are read only when they are regular files within the size limit of the resource
// policy (core/limits.hpp); outputs are checked writable before any work; messages stay short.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "acyclic/core/error.hpp"
#include "acyclic/core/files.hpp"
#include "acyclic/core/limits.hpp"
#include "core/xml_scan.hpp"

using namespace acyclic;
namespace fs = std::filesystem;

namespace {
std::string fileErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "<no error>";
}

fs::path tempDir() {
  const fs::path d = fs::temp_directory_path() / ("acyclic_test_files_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}
}  // namespace

TEST(Files, FifoIsRefusedWithoutBlocking) {
  const fs::path fifo = tempDir() / "pipe.yaml";
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // Without O_NONBLOCK this open would wait forever for a writer.
  EXPECT_EQ(fileErrorOf([&] { readFile(fifo.string()); }),
            fifo.string() + ": is not a regular file (a FIFO, device or socket): only regular files are read");
  EXPECT_NE(whyNotReadable(fifo.string()).find("not a regular file"), std::string::npos);
  fs::remove(fifo);
}

TEST(Files, DevicesAndFoldersAreRefused) {
  EXPECT_NE(fileErrorOf([] { readFile("/dev/zero"); }).find("/dev/zero: is not a regular file"), std::string::npos);
  EXPECT_NE(fileErrorOf([] { readFile("/"); }).find("is a directory"), std::string::npos);
  EXPECT_EQ(fileErrorOf([] { readFile("/nonexistent/x.yaml"); }), "/nonexistent/x.yaml: file not found");
  EXPECT_EQ(whyNotReadable("/nonexistent/x.yaml"), "not found");
  EXPECT_EQ(whyNotReadable("/dev/null").find("is not a regular file"), 0u);
}

TEST(Files, SizeIsCheckedBeforeReading) {
  const fs::path big = tempDir() / "big.yaml";
  {
    std::ofstream out(big);
    out << std::string(4097, 'a');
  }
  EXPECT_EQ(readFile(big.string()).size(), 4097u);
  const std::string msg = fileErrorOf([&] { readFile(big.string(), 4096); });
  EXPECT_NE(msg.find(big.string() + ": file is 0.0 MB, above the limit of 0.0 MB"), std::string::npos) << msg;
  // A sparse file of 1 GB: refused from its size alone (nothing is read or allocated).
  const fs::path sparse = tempDir() / "sparse.json";
  fs::resize_file(big, 0);
  { std::ofstream(sparse.string()); }
  fs::resize_file(sparse, std::uintmax_t(1) << 30);
  const std::string m2 = fileErrorOf([&] { readFile(sparse.string()); });
  EXPECT_NE(m2.find("file is 1073.7 MB, above the limit of 16.8 MB"), std::string::npos) << m2;
  EXPECT_NE(fileErrorOf([&] { checkFileSize(sparse.string(), limits::kMaxMeshFileBytes); }).find("above the limit"),
            std::string::npos);
  fs::remove(sparse);
  fs::remove(big);
}

TEST(Files, WritabilityIsCheckedUpFront) {
  const fs::path dir = tempDir();
  EXPECT_NO_THROW(checkWritable((dir / "plan.json").string(), "-o"));
  EXPECT_FALSE(fs::exists(dir / "plan.json"));  // the probe leaves nothing behind
  EXPECT_NE(fileErrorOf([&] {
              checkWritable((dir / "no_such_folder" / "p.json").string(), "-o");
            }).find(": -o: cannot write: folder '"),
            std::string::npos);
  EXPECT_NE(fileErrorOf([&] { checkWritable(dir.string(), "-o"); }).find("is a directory"), std::string::npos);
  EXPECT_NE(fileErrorOf([] { checkWritable("/dev/null", "-o"); }).find("is not a regular file"), std::string::npos);
  // /proc accepts no new file, not even from root (the tests may run as root).
  EXPECT_NE(fileErrorOf([] { checkWritable("/proc/version", "-o"); }).find("/proc/version: -o: cannot write in folder"),
            std::string::npos);
}

TEST(Errors, QuotedValuesAndNumbersStayShort) {
  const InputError e(std::string(50'000'000, 'n') + ".yaml", "name", std::string(10'000'000, 'x'));
  EXPECT_LT(std::string(e.what()).size(), 2000u);
  EXPECT_NE(std::string(e.what()).find("... (50000005 characters)"), std::string::npos);
  EXPECT_EQ(formatNumber(1.7976931348623157e308), "1.7976931348623157e+308");
  EXPECT_EQ(formatNumber(0.1), "0.1");
  EXPECT_EQ(formatNumber(1e-300), "1e-300");
  EXPECT_EQ(formatNumber(-5), "-5");
  EXPECT_EQ(quoteCapped("abc", 5), "abc");
  EXPECT_EQ(quoteCapped("abcdef", 3), "abc... (6 characters)");
}

TEST(XmlScan, WellFormedDocumentsAreScanned) {
  const auto e =
      scanXml("<?xml version='1.0'?>\n<!-- c -->\n<robot name=\"r\">\n  <a x='1 &amp; 2'/>\n  <b><c/></b>\n</robot>\n",
              "f.srdf");
  ASSERT_EQ(e.size(), 4u);
  EXPECT_EQ(e[0].name, "robot");
  EXPECT_EQ(*e[0].attribute("name"), "r");
  EXPECT_EQ(*e[1].attribute("x"), "1 & 2");
  EXPECT_EQ(e[1].line, 4);
  EXPECT_EQ(e[3].name, "c");
  EXPECT_EQ(e[3].parent, 2);
  EXPECT_EQ(e[1].attribute("y"), nullptr);
}

TEST(XmlScan, MalformedDocumentsAreRefusedWithTheirLine) {
  auto err = [](const std::string& text) { return fileErrorOf([&] { scanXml(text, "f.srdf"); }); };
  EXPECT_EQ(err("<robot>\n<group>\n</robot>"),
            "f.srdf: line 3: malformed XML: closing tag </robot> does not match <group> of line 2");
  EXPECT_EQ(err("<robot>\n <group>\n"), "f.srdf: line 2: malformed XML: element <group> of line 2 is not closed");
  EXPECT_EQ(err("<robot a=1/>"), "f.srdf: line 1: malformed XML: attribute 'a' of <robot>: expected a quoted value");
  EXPECT_EQ(err("<robot a='1' a='2'/>"), "f.srdf: line 1: malformed XML: attribute 'a' given twice in <robot>");
  EXPECT_EQ(err("<robot/><robot/>"), "f.srdf: line 1: malformed XML: a second root element <robot>");
  EXPECT_EQ(err("<robot><!-- x </robot>"), "f.srdf: line 1: malformed XML: unterminated comment");
  EXPECT_EQ(err("hello"), "f.srdf: line 1: malformed XML: text outside the root element");
  EXPECT_EQ(err(""), "f.srdf: line 1: malformed XML: no element");
  EXPECT_EQ(err("<robot"), "f.srdf: line 1: malformed XML: unterminated tag <robot>");
  // Depth costs no recursion: 200 000 nested elements are scanned (and refused when unclosed).
  std::string deep;
  for (int i = 0; i < 200000; ++i) deep += "<a>";
  EXPECT_NE(err(deep).find("is not closed"), std::string::npos);
}
