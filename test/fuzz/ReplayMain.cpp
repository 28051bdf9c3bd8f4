// A plain driver for the fuzz targets in builds without libFuzzer: runs LLVMFuzzerTestOneInput once on
// every file named on the command line or found (recursively) in a named directory. A crash, a sanitizer
// report or an exception escaping the target fails the run; the file being run is printed first.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size);

namespace
{
    int runFile(const std::filesystem::path &p)
    {
        std::ifstream in(p, std::ios::binary);
        if (!in)
        {
            std::cerr << "replay: cannot read " << p << "\n";
            return 1;
        }
        const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        std::cerr << "replay: " << p.string() << " (" << bytes.size() << " bytes)\n";
        LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t *>(bytes.data()), bytes.size());
        return 0;
    }
}  // namespace

int main(int argc, char **argv)
{
    int failures = 0;
    std::size_t count = 0;
    for (int i = 1; i < argc; ++i)
    {
        const std::filesystem::path arg(argv[i]);
        if (std::filesystem::is_directory(arg))
        {
            std::vector<std::filesystem::path> files;
            for (const auto &e : std::filesystem::recursive_directory_iterator(arg))
                if (e.is_regular_file())
                    files.push_back(e.path());
            std::sort(files.begin(), files.end());
            for (const auto &f : files)
            {
                failures += runFile(f);
                ++count;
            }
        }
        else
        {
            failures += runFile(arg);
            ++count;
        }
    }
    std::cout << "replay: ran " << count << " inputs, " << failures << " unreadable\n";
    return failures == 0 && count > 0 ? 0 : 1;
}
