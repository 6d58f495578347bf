// core/atomic_file and core/staged_folder: links replaced and never followed, no temporary left
// behind on success or failure, all-or-none batches, ordinary permissions.
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/staged_folder.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace kyvadlo;

namespace {

struct scratch {
    fs::path dir;
    scratch() {
        std::string t = (fs::temp_directory_path() / "kyvadlo-atomic-XXXXXX").string();
        REQUIRE(::mkdtemp(t.data()) != nullptr);
        dir = t;
    }
    ~scratch() {
        std::error_code ec;
        fs::remove_all(dir, ec);
    }
    std::string operator/(const std::string& name) const { return (dir / name).string(); }
};

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::vector<std::string> names(const fs::path& dir) {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace

TEST_CASE("write_file_atomic: a link at the destination is replaced, its target untouched") {
    scratch s;
    write_file_atomic(s / "victim", "theirs");
    fs::create_symlink(s / "victim", s / "out.txt");
    write_file_atomic(s / "out.txt", "ours");
    CHECK(!fs::is_symlink(s / "out.txt"));
    CHECK(slurp(s / "out.txt") == "ours");
    CHECK(slurp(s / "victim") == "theirs");
    CHECK(names(s.dir) == std::vector<std::string>{"out.txt", "victim"});
}

TEST_CASE("write_file_atomic: mode 0666 less the umask, like any new file") {
    scratch s;
    const mode_t old = ::umask(027);
    write_file_atomic(s / "f", "x");
    ::umask(old);
    struct stat st{};
    REQUIRE(::stat((s / "f").c_str(), &st) == 0);
    CHECK((st.st_mode & 0777) == 0640);
}

TEST_CASE("write_file_atomic: a folder at the destination is refused, a FIFO written to") {
    scratch s;
    fs::create_directory(s / "d");
    CHECK_THROWS_AS(write_file_atomic(s / "d", "x"), usage_error);
    CHECK(fs::is_directory(s / "d"));
    REQUIRE(::mkfifo((s / "p").c_str(), 0600) == 0);
    const int rd = ::open((s / "p").c_str(), O_RDONLY | O_NONBLOCK);  // a reader, so the writer does not wait
    REQUIRE(rd >= 0);
    write_file_atomic(s / "p", "through");
    char buf[16] = {0};
    CHECK(::read(rd, buf, sizeof buf) == 7);
    ::close(rd);
    CHECK(std::string(buf) == "through");
    CHECK(fs::is_fifo(s / "p"));
    CHECK(names(s.dir) == std::vector<std::string>{"d", "p"});
}

TEST_CASE("write_files_atomic: all or none") {
    scratch s;
    write_file_atomic(s / "a", "old a");
    // The second file cannot be created (its folder is missing): the first stays as it was.
    CHECK_THROWS_AS(write_files_atomic({{s / "a", "new a"}, {s / "missing/b", "new b"}}), error);
    CHECK(slurp(s / "a") == "old a");
    CHECK(names(s.dir) == std::vector<std::string>{"a"});
    CHECK_THROWS_AS(write_files_atomic({{s / "a", "1"}, {s / "./a", "2"}}), usage_error);
    write_files_atomic({{s / "a", "new a"}, {s / "b", "new b"}});
    CHECK(slurp(s / "a") == "new a");
    CHECK(slurp(s / "b") == "new b");
}

TEST_CASE("staged_file: nothing left uncommitted; committed, the bytes written through fd()") {
    scratch s;
    write_file_atomic(s / "v", "old");
    {
        staged_file f(s / "v");
        REQUIRE(::write(f.fd(), "new", 3) == 3);
    }
    CHECK(slurp(s / "v") == "old");
    CHECK(names(s.dir) == std::vector<std::string>{"v"});
    {
        staged_file f(s / "v");
        REQUIRE(::write(f.fd(), "new", 3) == 3);
        f.commit();
    }
    CHECK(slurp(s / "v") == "new");
    CHECK(names(s.dir) == std::vector<std::string>{"v"});
}

TEST_CASE("random_suffix: 16 hexadecimal digits, not the same twice") {
    const std::string a = random_suffix(), b = random_suffix();
    CHECK(a.size() == 16);
    CHECK(a.find_first_not_of("0123456789abcdef") == std::string::npos);
    CHECK(a != b);
}

TEST_CASE("staged_folder: swapped in whole over a folder or a link; nothing left uncommitted") {
    scratch s;
    fs::create_directory(s / "seq");
    write_file_atomic(s / "seq/frame-1.png", "old 1");
    write_file_atomic(s / "seq/frame-2.png", "old 2");
    {
        staged_folder f(s / "seq");
        f.write("frame-1.png", "new 1");
    }  // abandoned
    CHECK(names(s / "seq") == std::vector<std::string>{"frame-1.png", "frame-2.png"});
    CHECK(names(s.dir) == std::vector<std::string>{"seq"});
    {
        staged_folder f(s / "seq");
        f.write("frame-1.png", "new 1");
        f.commit();
    }
    CHECK(names(s / "seq") == std::vector<std::string>{"frame-1.png"});  // no stale frame 2
    CHECK(slurp(s / "seq/frame-1.png") == "new 1");
    CHECK(names(s.dir) == std::vector<std::string>{"seq"});

    fs::create_directory(s / "theirs");
    write_file_atomic(s / "theirs/keep", "k");
    fs::create_directory_symlink(s / "theirs", s / "linked");
    {
        staged_folder f(s / "linked");
        f.write("frame-1.png", "x");
        f.commit();
    }
    CHECK(!fs::is_symlink(s / "linked"));
    CHECK(names(s / "linked") == std::vector<std::string>{"frame-1.png"});
    CHECK(names(s / "theirs") == std::vector<std::string>{"keep"});
}
