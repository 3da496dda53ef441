// SPDX-License-Identifier: MIT
// Scene files, the layout they imply, and the example renderer against closed-form radiance.
#include "render/renderer.hpp"
#include "render/scene.hpp"
#include "strata/engine.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>
#include <unistd.h>

namespace {

using namespace strata;

std::string example(const std::string& name) {
    return std::string(STRATA_SOURCE_DIR) + "/examples/scenes/" + name + ".json";
}

/// parse_scene refuses `text` with a message that holds `needle`.
void expect_refused(const std::string& text, const std::string& needle) {
    try {
        parse_scene(text);
        ADD_FAILURE() << "accepted: " << text;
    } catch (const scene_error& e) {
        EXPECT_NE(std::string(e.what()).find(needle), std::string::npos)
            << "message: " << e.what() << "\nexpected: " << needle;
    }
}

bool has_column(const scene& s, dimension_kind kind) {
    const sample_layout l = resolve_layout(s.film, sampling_for(s).request);
    for (const column& c : l.columns)
        if (c.kind == kind) return true;
    return false;
}

TEST(Scenes, ExamplesAskOnlyForTheirEffects) {
    const scene checker = load_scene(example("checkerboard"));
    EXPECT_FALSE(has_column(checker, dimension_kind::lens));
    EXPECT_FALSE(has_column(checker, dimension_kind::time));
    EXPECT_EQ(resolve_layout(checker.film, sampling_for(checker).request).columns.size(), 2u)
        << "a pinhole scene with one point light needs the image samples only";

    const scene_request defocus = sampling_for(load_scene(example("defocus"))).request;
    EXPECT_TRUE(defocus.lens);
    EXPECT_FALSE(defocus.time);
    EXPECT_TRUE(defocus.arrays_1d.empty() && defocus.arrays_2d.empty());

    const scene_request motion = sampling_for(load_scene(example("motion-blur"))).request;
    EXPECT_FALSE(motion.lens);
    EXPECT_TRUE(motion.time);

    const scene_sampling soft = sampling_for(load_scene(example("soft-shadows")));
    EXPECT_FALSE(soft.request.lens || soft.request.time);
    EXPECT_TRUE(soft.request.arrays_1d.empty());
    EXPECT_EQ(soft.request.arrays_2d, (std::vector<uint32_t>{4}));
    EXPECT_EQ(soft.vertices.at(0).light_point, 0);

    // Thin lens, motion, an area and a point light (1D choice), glossy + sky (BSDF), depth 2.
    const scene_sampling all = sampling_for(load_scene(example("everything")));
    EXPECT_TRUE(all.request.lens && all.request.time);
    EXPECT_EQ(all.request.arrays_1d, (std::vector<uint32_t>{4, 4}));
    EXPECT_EQ(all.request.arrays_2d, (std::vector<uint32_t>{4, 4, 1, 4, 4}));
    ASSERT_EQ(all.vertices.size(), 2u);
    EXPECT_EQ(all.vertices[0].bounce, 2);
    EXPECT_EQ(all.vertices[1].bounce, -1) << "the last vertex does not continue the path";
}

TEST(Scenes, EffectsAppearOnlyWhenTheyDoSomething) {
    scene s = parse_scene(R"({"lights": [{"type": "point", "position": [0, 5, 0]}],
                              "surfaces": [{"type": "sphere", "center": [0, 0, 0],
                                            "velocity": [1, 0, 0]}],
                              "camera": {"type": "thin-lens", "aperture_radius": 0}})");
    EXPECT_FALSE(sampling_for(s).request.lens) << "aperture 0 is a pinhole";
    EXPECT_FALSE(sampling_for(s).request.time) << "no shutter: the sphere does not blur";
    s.shutter = {0, 1};
    EXPECT_TRUE(sampling_for(s).request.time);
    s.surfaces[0].velocity = {};
    EXPECT_FALSE(sampling_for(s).request.time) << "an open shutter over a static scene";
}

TEST(Scenes, InvalidScenesNameTheJsonPathAndTheRange) {
    const std::string light = R"("lights": [{"type": "point", "position": [0, 5, 0]}])";
    const std::string plane = R"("surfaces": [{"type": "plane", "point": [0, 0, 0]}])";
    const std::pair<std::string, std::string> cases[] = {
        {"{", "not valid JSON"},
        {R"({"film": {"spp": 1e400}})", "not valid JSON"}, // once an uncaught out_of_range
        {"{" + plane + "}", "lights: missing"},
        {R"({"lights": [], )" + plane + "}", "lights: expected at least one light"},
        {"{" + light + ", " + plane + R"(, "film": {"spp": 0}})",
         "film.spp: expected an integer in [1, 65536], got 0"},
        {"{" + light + ", " + plane + R"(, "film": {"sampler": "pmj03"}})",
         "film.sampler: expected one of random|stratified|lhs|zero-two"},
        {"{" + light + ", " + plane + R"(, "colour": 1})", "colour: unknown field"},
        {"{" + light + R"(, "surfaces": [{"type": "sphere", "center": [0, 0, 0], "radius": -1}]})",
         "surfaces[0].radius: expected a number in [1e-09, 1e+06], got -1"},
        {"{" + light + R"(, "surfaces": [{"type": "plane", "point": [0, 0]}]})",
         "surfaces[0].point: expected [x, y, z] of three numbers"},
        {"{" + plane + R"(, "lights": [{"type": "point", "position": [0, 1, 0]},
                   {"type": "area", "center": [0, 2, 0], "edge_u": [1, 0, 0], "edge_v": [2, 0, 0]}]})",
         "lights[1].edge_v: must not be parallel to edge_u"},
        {"{" + light + ", " + plane +
             R"(, "camera": {"position": [0, 1, 0], "look_at": [0, 0, 0]}})",
         "camera.up: must not be parallel to the view direction"},
        {"{" + light + ", " + plane + R"(, "camera": {"aperture_radius": 0.1}})",
         "need \"type\": \"thin-lens\""},
        {"{" + light + ", " + plane + R"(, "shutter": {"open": 1, "close": 0}})",
         "shutter.close: must not be before shutter.open"},
        {"{" + light + ", " + plane + R"(, "integrator": {"max_depth": 9}})",
         "integrator.max_depth: expected an integer in [1, 8]"},
        {"{" + light + R"(, "surfaces": [{"type": "plane", "point": [0, 0, 0], "exponent": 3}]})",
         "surfaces[0].exponent: only glossy surfaces"},
    };
    for (const auto& [text, needle] : cases)
        expect_refused(text, needle);
    EXPECT_THROW(load_scene("/nonexistent/scene.json"), scene_error);
}

/// A camera straight above a horizontal diffuse plane: the centre pixel's centre ray hits the
/// point right below the camera.
scene looking_down(uint32_t spp) {
    scene s = parse_scene(R"({
        "film": {"width": 3, "height": 3, "sampler": "stratified"},
        "camera": {"position": [0, 4, 0], "look_at": [0, 0, 0], "up": [0, 0, 1], "fov": 1},
        "lights": [{"type": "point", "position": [0, 2, 0], "intensity": 7}],
        "surfaces": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "albedo": 0.6}]
    })");
    s.film.spp = spp;
    return s;
}

TEST(Renderer, PointLightMatchesTheClosedForm) {
    // Radiance of a Lambertian point under a point light at height h: (rho / pi) I / h^2.
    scene s = looking_down(1);
    s.film.jitter = false; // the pixel centre exactly
    const render::image img = render::render_scene(s);
    EXPECT_NEAR(img.pixels[4], 0.6 / std::numbers::pi * 7 / 4, 1e-6);
}

TEST(Renderer, AreaLightMatchesTheClosedForm) {
    // A square light of half side a, radiance L, at height h over the point: irradiance
    // E = 4 L X / sqrt(1 + X^2) atan(X / sqrt(1 + X^2)), X = a / h (four corner rectangles of
    // the parallel-rectangle form factor), and the reflected radiance is rho / pi * E.
    scene s = looking_down(64);
    s.lights[0].kind = light_kind::area;
    s.lights[0].position = {0, 1, 0};
    s.lights[0].edge_u = {1, 0, 0}; // a = 0.5, h = 1, facing down: u x v = -y
    s.lights[0].edge_v = {0, 0, 1};
    s.lights[0].intensity = 3;
    s.integrator.light_samples = 64;
    s.film.width = s.film.height = 1; // the one pixel sees the centre (fov 1 degree: ~0.03 wide)
    const double X = 0.5, root = std::sqrt(1 + X * X);
    const double expected = 0.6 / std::numbers::pi * 4 * 3 * X / root * std::atan(X / root);
    const render::image img = render::render_scene(s);
    EXPECT_NEAR(img.pixels[0], expected, 0.01 * expected);
}

TEST(Renderer, DeterministicAcrossThreadsAndIsas) {
    scene s = load_scene(example("everything"));
    s.film.width = 40;
    s.film.height = 24;
    s.film.spp = 4;
    render::render_options one, many;
    one.threads = 1;
    one.isa = "scalar";
    many.threads = 8;
    const render::image a = render::render_scene(s, one), b = render::render_scene(s, many);
    EXPECT_EQ(a.pixels, b.pixels);
    EXPECT_GT(render::rmse(
                  a, render::image{a.width, a.height, std::vector<float>(a.pixels.size(), 0.0f)}),
              0.01)
        << "the image is not black";
}

TEST(Renderer, ImagesRoundTripAndPngsAreEncoded) {
    render::image img{3, 2, {0, 0.25f, 0.5f, 0.75f, 1, 2}};
    const std::string bytes = render::encode_image(img);
    render::image back;
    ASSERT_TRUE(render::decode_image(bytes, back));
    EXPECT_EQ(back.pixels, img.pixels);
    // Truncated, padded or mislabelled bytes are refused, never read past.
    EXPECT_FALSE(render::decode_image(bytes.substr(0, bytes.size() - 1), back));
    EXPECT_FALSE(render::decode_image(bytes + "x", back));
    EXPECT_FALSE(render::decode_image("STRAIMG1", back));
    std::string huge = bytes;
    huge[8] = '\xff'; // width 255 + ...: the size no longer matches
    EXPECT_FALSE(render::decode_image(huge, back));
    const std::string png = render::encode_png(img);
    ASSERT_GT(png.size(), 8u);
    EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    EXPECT_THROW(render::rmse(img, render::image{1, 1, {0}}), std::invalid_argument);
}

TEST(Scenes, TextAfterANulByteIsNotIgnored) {
    // Guard: parse_scene refuses any NUL byte.  nlohmann's parser stopped at the first one, so
    // garbage after it was accepted where the same garbage without it is refused.
    const std::string valid = R"({"lights": [{"type": "point", "position": [0, 1, 0]}],
                                  "surfaces": []})";
    ASSERT_NO_THROW(parse_scene(valid));
    for (const std::string& tail : {std::string("garbage"), std::string("}"), std::string()}) {
        const std::string text = valid + std::string(1, '\0') + tail;
        try {
            parse_scene(text);
            ADD_FAILURE() << "accepted a NUL byte followed by '" << tail << "'";
        } catch (const scene_error& e) {
            EXPECT_NE(
                std::string(e.what()).find("NUL byte at offset " + std::to_string(valid.size())),
                std::string::npos)
                << e.what();
        }
        if (!tail.empty()) {
            EXPECT_THROW(parse_scene(valid + tail), scene_error);
        }
    }
    // Inside a string too: a NUL there is no JSON text either.
    using namespace std::string_literals; // ""s keeps the embedded NUL and knows its length
    EXPECT_THROW(parse_scene("{\"film\": {\"sampler\": \"zero-two\0\"}}"s), scene_error);
}

TEST(Scenes, DirectionsOfAnyFiniteMagnitudeRenderTheSameImage) {
    // Guard: directions (camera.up, plane and disk normals) are scaled by an exact power of two at
    // parse time.  A normal of [0, 1e200, 0] overflowed in its length (an all-black image), and
    // one of [0, 1e-200, 0] underflowed to "must not be zero".
    const std::string base = R"({
        "film": {"width": 12, "height": 8, "spp": 2, "sampler": "stratified"},
        "camera": {"position": [0, 1, -4], "look_at": [0, 0.6, 10], "up": [0, UP, 0]},
        "lights": [{"type": "point", "position": [0, 10, 4], "intensity": 220}],
        "surfaces": [
            {"type": "plane", "point": [0, 0, 0], "normal": [0, PLANE, 0], "texture": "checker"},
            {"type": "disk", "center": [0, 0.5, 3], "normal": [0, 0, -DISK], "radius": 0.5}
        ]
    })";
    auto scene_with = [&](const std::string& key, const std::string& value) {
        std::string text = base;
        for (const std::string k : {"UP", "PLANE", "DISK"})
            text.replace(text.find(k), k.size(), k == key ? value : "1");
        return parse_scene(text);
    };
    render::render_options one;
    one.threads = 1;
    const render::image expected = render::render_scene(scene_with("", ""), one);
    ASSERT_GT(render::rmse(expected, render::image{12, 8, std::vector<float>(96, 0.0f)}), 0.01);
    for (const std::string key : {"UP", "PLANE", "DISK"})
        for (const std::string value :
             {"1e200", "1e308", "1.7976931348623157e308", "1e-200", "4.9e-324", "3"}) {
            SCOPED_TRACE(key + " = " + value);
            scene s;
            ASSERT_NO_THROW(s = scene_with(key, value));
            EXPECT_EQ(render::render_scene(s, one).pixels, expected.pixels);
        }
    // Zero is still refused, with the key named.
    try {
        scene_with("PLANE", "0");
        ADD_FAILURE() << "a zero normal was accepted";
    } catch (const scene_error& e) {
        EXPECT_NE(std::string(e.what()).find("surfaces[0].normal: must not be zero"),
                  std::string::npos)
            << e.what();
    }
}

TEST(Scenes, PointsAndDisplacementsOutsideTheBoundAreRefusedByKey) {
    // Guard: positions, centres, edges and velocities are bounded like every other coordinate
    // (1e6): a point of 1e200 made the products of the renderer overflow.
    const std::string light = R"({"type": "point", "position": [0, 5, 0]})";
    const std::string plane = R"({"type": "plane", "point": [0, 0, 0]})";
    const std::pair<std::string, std::string> cases[] = {
        {R"({"camera": {"position": [0, 1e200, 0]}, "lights": [)" + light + "], \"surfaces\": [" +
             plane + "]}",
         "camera.position: expected numbers in [-1e+06, 1e+06]"},
        {R"({"camera": {"look_at": [1e7, 0, 0]}, "lights": [)" + light + "], \"surfaces\": [" +
             plane + "]}",
         "camera.look_at: expected numbers in"},
        {R"({"lights": [{"type": "point", "position": [0, -1e300, 0]}], "surfaces": [)" + plane +
             "]}",
         "lights[0].position: expected numbers in"},
        {R"({"lights": [{"type": "area", "center": [0, 2, 0], "edge_u": [1e200, 0, 0]}],
             "surfaces": [)" +
             plane + "]}",
         "lights[0].edge_u: expected numbers in"},
        {R"({"lights": [)" + light +
             R"(], "surfaces": [{"type": "sphere", "center": [0, 0, 0], "velocity": [0, 0, 1e9]}]})",
         "surfaces[0].velocity: expected numbers in"},
    };
    for (const auto& [text, needle] : cases)
        expect_refused(text, needle);
}

} // namespace
