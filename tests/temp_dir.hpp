// A unique directory under the system temp directory, removed on
// destruction; named after the running test so leftovers are traceable.
#pragma once

#include <unistd.h>

#include <atomic>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include <gtest/gtest.h>

namespace whitted::test {

class TempDir {
public:
    explicit TempDir(const std::string& prefix = "whitted-test") {
        static std::atomic<int> counter{0};
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        std::string name = prefix + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
        if (info) name += std::string("-") + info->name();
        for (char& ch : name)  // parameterised names hold '/', which would nest directories
            if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '-') ch = '_';
        path_ = std::filesystem::temp_directory_path() / name;
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~TempDir() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    const std::filesystem::path& path() const { return path_; }
    std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

    std::filesystem::path write(const std::string& name, std::string_view contents) const {
        std::filesystem::path p = path_ / name;
        std::ofstream out(p, std::ios::binary);
        out << contents;
        out.close();
        EXPECT_TRUE(out) << "cannot write " << p;
        return p;
    }

private:
    std::filesystem::path path_;
};

}  // namespace whitted::test
