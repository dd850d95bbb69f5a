// golden_check — compares a rendered PNG with its golden image under the
// golden rule (GoldenRule in src/render/image.h, docs/rendering.md).
//
//   golden_check [--rule NAME] ACTUAL.png GOLDEN.png DIFF.png
//
// --rule picks one of the named rules beside GoldenRule (namedGoldenRule in
// src/render/image.h: "web", "web-desktop"); without it, the default rule.
// Prints the figures of the comparison. On failure (or when the sizes
// differ) the diff image (differing pixels in red over a grey copy, the
// worst tile outlined in yellow) is written to DIFF.png, the bound that
// failed is named, and the paths are printed. The rules are compiled in: the
// default for every desktop golden, in the render tests and the window test
// alike.
#include <cstdio>
#include <string>

#include "render/image.h"

int main(int argc, char** argv) {
    const char* usage = "usage: golden_check [--rule NAME] ACTUAL.png GOLDEN.png DIFF.png\n";
    int first = 1;
    const gimbal::GoldenRule* named = nullptr;
    if (argc > 1 && std::string(argv[1]) == "--rule") {
        if (argc < 3) {
            std::fprintf(stderr, "%s", usage);
            return 2;
        }
        named = gimbal::namedGoldenRule(argv[2]);
        if (!named) {
            std::fprintf(stderr, "golden_check: no rule named \"%s\" (known: %s)\n", argv[2],
                         gimbal::goldenRuleNames().c_str());
            return 2;
        }
        first = 3;
    }
    if (argc - first != 3) {
        std::fprintf(stderr, "%s", usage);
        return 2;
    }
    const std::string actualPath = argv[first];
    const std::string goldenPath = argv[first + 1];
    const std::string diffPath = argv[first + 2];
    const gimbal::GoldenRule rule = named ? *named : gimbal::GoldenRule{};

    auto golden = gimbal::readPng(goldenPath);
    if (!golden) {
        std::fprintf(stderr, "golden image missing or unreadable: %s (%s); run %s\n", goldenPath.c_str(),
                     golden.error().c_str(),
                     named && named == gimbal::namedGoldenRule("web") ? "tests/web/test_page.py --update"
                                                                      : "scripts/update-goldens");
        return 1;
    }
    auto actual = gimbal::readPng(actualPath);
    if (!actual) {
        std::fprintf(stderr, "%s\n", actual.error().c_str());
        return 1;
    }
    auto comparison = gimbal::compareImages(actual.value(), golden.value(), rule);
    if (!comparison) {
        std::fprintf(stderr, "%s against %s: %s\n", actualPath.c_str(), goldenPath.c_str(), comparison.error().c_str());
        return 1;
    }
    const auto& c = comparison.value();
    std::printf("%s: %s\n", actualPath.c_str(), c.summary(rule).c_str());
    if (!c.passes(rule)) {
        auto written = gimbal::writePngAtomic(c.diff, diffPath);
        std::fprintf(stderr, "image differs from its golden: %s\n  actual: %s\n  golden: %s\n  diff:   %s%s\n",
                     c.summary(rule).c_str(), actualPath.c_str(), goldenPath.c_str(), diffPath.c_str(),
                     written ? "" : (" (not written: " + written.error() + ")").c_str());
        return 1;
    }
    return 0;
}
