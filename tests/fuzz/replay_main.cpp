// replay_main.cpp — runs a fuzz target's entry point over every file of its
// corpus, without libFuzzer: the seeds (and any finding added to the corpus)
// are replayed by ctest in the normal and the sanitized builds, with the
// target's own checks (each aborts on a violated property).
//
//   replay_TARGET CORPUS_FOLDER...
//
// Exit 0 when every input ran; 1 when a folder is missing or empty (a corpus
// that silently vanished would make the test pass on nothing).
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
    namespace fs = std::filesystem;
    if (argc < 2) {
        std::fprintf(stderr, "usage: %s CORPUS_FOLDER...\n", argv[0]);
        return 2;
    }
    for (int i = 1; i < argc; ++i) {
        std::vector<fs::path> inputs;
        std::error_code ec;
        for (const auto& entry : fs::directory_iterator(argv[i], ec))
            if (entry.is_regular_file()) inputs.push_back(entry.path());
        if (ec || inputs.empty()) {
            std::fprintf(stderr, "%s: no corpus here%s%s\n", argv[i], ec ? ": " : "", ec ? ec.message().c_str() : "");
            return 1;
        }
        std::sort(inputs.begin(), inputs.end());
        for (const fs::path& input : inputs) {
            std::ifstream in(input, std::ios::binary);
            const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
            LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
        }
        std::printf("%s: %zu inputs replayed\n", argv[i], inputs.size());
    }
    return 0;
}
