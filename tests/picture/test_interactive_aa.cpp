// Anti-aliasing while something moves (render/renderer.h): interactive
// frames skip the edge strips only where RendererOptions asks for it (the
// web page under SwiftShader), and the still frame keeps them.
#include "picture/picture.h"

#include "offscreen.h"
#include "scene/scene_edit.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <vector>

namespace gimbal {
namespace {

class InteractiveEdges : public ::testing::Test {
protected:
    void SetUp() override { off_.open(); }

    // A renderer of its own in the offscreen context, with the sword and fonts.
    std::unique_ptr<Renderer> renderer(const RendererOptions& options) {
        auto made = Renderer::create(off_.context->loader(), options);
        EXPECT_TRUE(made.ok()) << made.error();
        if (!made.ok()) return nullptr;
        auto sword = loadBuiltinSword();
        EXPECT_TRUE(sword.ok()) << sword.error();
        std::unique_ptr<Renderer> r = made.take();
        if (sword.ok()) r->setBody(sword.value(), false);
        uploadFonts(*r, *off_.ui);
        return r;
    }

    std::vector<std::uint8_t> draw(Renderer& renderer, bool interactive) {
        Scene scene;
        scene.eulerDeg = {30.0, 35.0, 45.0};
        refreshDerived(scene);
        PictureOptions options;
        options.width = kOffscreenWidth;
        options.height = kOffscreenHeight;
        renderer.setInteractive(interactive);
        auto drawn = drawPicture(renderer, *off_.ui, scene, options);
        EXPECT_TRUE(drawn.ok()) << drawn.error();
        return off_.topDownPixels();
    }

    Offscreen off_;
};

RendererOptions withAntiAliasing(AntiAliasing mode, bool edgesOnlyWhenStill = false) {
    RendererOptions options;
    options.antiAliasing = mode;
    options.edgesOnlyWhenStill = edgesOnlyWhenStill;
    return options;
}

TEST_F(InteractiveEdges, AreSkippedWhileMovingOnlyWhereAskedAndKeptWhenStill) {
    auto none = renderer(withAntiAliasing(AntiAliasing::None));
    auto edges = renderer(withAntiAliasing(AntiAliasing::Edges));
    auto page = renderer(withAntiAliasing(AntiAliasing::Edges, true));
    ASSERT_TRUE(none && edges && page);
    const auto bare = draw(*none, false);
    const auto stripped = draw(*edges, false);
    ASSERT_NE(stripped, bare) << "the edge strips change no pixel: the comparison below proves nothing";
    EXPECT_EQ(draw(*edges, true), stripped) << "interactive frames keep the strips unless asked";
    EXPECT_EQ(draw(*page, true), bare) << "asked: a moving frame is drawn without them";
    EXPECT_EQ(draw(*page, false), stripped) << "and the still frame with them";
}

}  // namespace
}  // namespace gimbal
