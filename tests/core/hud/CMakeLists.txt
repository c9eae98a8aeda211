surround_test(hud_test SOURCES hud_renderer_test.cpp mp4_writer_test.cpp DEPS surround::hud)
