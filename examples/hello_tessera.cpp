// The smallest use of the library: build a scene in code, render it, write a PNG.
#include <cstdio>
#include <memory>

#include <tessera/tessera.h>

int main(int argc, char** argv) {
    const char* out = argc > 1 ? argv[1] : "hello_tessera.png";
    tessera::Scene scene;
    scene.width = 320;
    scene.height = 240;
    scene.background = {0.1f, 0.1f, 0.15f};
    scene.camera =
        tessera::look_at({0, 0, 4}, {0, 0, 0}, {0, 1, 0}, 45.0f, 320.0f / 240.0f, 0.5f, 20.0f);
    scene.lights.push_back({tessera::LightType::Ambient, {0.2f, 0.2f, 0.2f}});
    tessera::Light light;
    light.position = {2, 3, 4};
    scene.lights.push_back(light);
    tessera::Material red;
    red.od = {0.9f, 0.2f, 0.1f};
    red.ks = 0.5f;
    red.n = 20.0f;
    scene.materials.push_back(red);
    scene.objects.push_back(
        {"ball", std::make_shared<const tessera::Mesh>(tessera::make_sphere(1.0f, 24, 48)),
         glm::mat4(1.0f), 1});
    try {
        tessera::Renderer renderer;
        tessera::FrameBuffer frame;
        const tessera::Stats& stats = renderer.render(scene, frame);
        tessera::write_png(frame, out);
        std::printf("wrote %s: %llu pixels shaded\n", out,
                    static_cast<unsigned long long>(stats.pixels_shaded));
    } catch (const tessera::Error& e) {
        std::fprintf(stderr, "hello_tessera: %s\n", e.what());
        return 2;
    }
    return 0;
}
