// Runs a fuzz entry point over every file of the directories (or files) given: the seed corpus
// as a regression test in builds without libFuzzer.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv)
{
    std::size_t inputs = 0;
    auto run = [&](const std::filesystem::path& p) {
        std::ifstream in(p, std::ios::binary);
        const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
        ++inputs;
    };
    for (int i = 1; i < argc; ++i) {
        const std::filesystem::path root(argv[i]);
        if (std::filesystem::is_directory(root)) {
            for (const auto& e : std::filesystem::recursive_directory_iterator(root))
                if (e.is_regular_file()) run(e.path());
        } else if (std::filesystem::is_regular_file(root)) {
            run(root);
        } else {
            std::fprintf(stderr, "%s: no such file or directory\n", argv[i]);
            return 2;
        }
    }
    // Also the empty input and a few byte patterns every parser must survive.
    LLVMFuzzerTestOneInput(nullptr, 0);
    const std::uint8_t junk[] = {0, 0xFF, '\n', ',', '#', 0x20, 0x4E, '\r'};
    for (std::size_t n = 1; n <= sizeof junk; ++n) LLVMFuzzerTestOneInput(junk, n);
    std::printf("%zu corpus inputs replayed without a crash\n", inputs);
    return inputs > 0 ? 0 : 1;
}
