// The renderer: a ramp drawn to PNG lands on the pixel rows the axes say, with background
// elsewhere; a spike among a million points is drawn; SVG is the same bytes every time.
#include <doctest/doctest.h>

#include <cairo.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>

#include "rig/plot/render.hpp"

using namespace rig::plot;

namespace {

// a PNG read back with cairo, pixels as 0xRRGGBB
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint32_t> pixels;
  [[nodiscard]] std::uint32_t at(int x, int y) const { return pixels[static_cast<std::size_t>(y * width + x)]; }
};

struct Reader {
  const std::string* bytes;
  std::size_t offset = 0;
};

cairo_status_t read_bytes(void* closure, unsigned char* data, unsigned int length) {
  auto* r = static_cast<Reader*>(closure);
  if (r->offset + length > r->bytes->size()) return CAIRO_STATUS_READ_ERROR;
  std::memcpy(data, r->bytes->data() + r->offset, length);
  r->offset += length;
  return CAIRO_STATUS_SUCCESS;
}

Image read_png(const std::string& bytes) {
  Reader reader{&bytes};
  cairo_surface_t* s = cairo_image_surface_create_from_png_stream(read_bytes, &reader);
  REQUIRE(cairo_surface_status(s) == CAIRO_STATUS_SUCCESS);
  Image img;
  img.width = cairo_image_surface_get_width(s);
  img.height = cairo_image_surface_get_height(s);
  const int stride = cairo_image_surface_get_stride(s);
  const unsigned char* data = cairo_image_surface_get_data(s);
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      std::uint32_t p = 0;
      std::memcpy(&p, data + y * stride + x * 4, 4);
      img.pixels.push_back(p & 0xffffffu);
    }
  cairo_surface_destroy(s);
  return img;
}

Values values(std::vector<double> v) { return std::make_shared<const std::vector<double>>(std::move(v)); }

// one panel, no grid, one series
Figure single(Values x, Values y) {
  Figure f;
  Panel p;
  p.grid = false;
  p.series.push_back({"y", std::move(x), std::move(y), palette(0), false});
  f.panels.push_back(std::move(p));
  f.x_label = "t [s]";
  return f;
}

constexpr std::uint32_t white = 0xffffff;

} // namespace

TEST_CASE("a straight ramp lands on the expected pixel rows of a PNG, the background elsewhere") {
  std::vector<double> x, y;
  for (int i = 0; i <= 100; ++i) x.push_back(i * 0.1), y.push_back(i * 0.1);
  const Figure f = single(values(x), values(y));
  for (double dpi : {96.0, 192.0}) {
    const Page page{400, 300, dpi};
    const double scale = dpi / 96;
    const Image img = read_png(render(f, page, Format::png));
    CHECK(img.width == static_cast<int>(400 * scale));
    CHECK(img.height == static_cast<int>(300 * scale));
    const PanelLayout p = layout(f, page).at(0);
    // the plot area's inside, in device pixels, away from the frame
    const int x0 = static_cast<int>(std::ceil(p.plot.x * scale)) + 3, x1 = static_cast<int>((p.plot.x + p.plot.w) * scale) - 3;
    const int y0 = static_cast<int>(std::ceil(p.plot.y * scale)) + 3, y1 = static_cast<int>((p.plot.y + p.plot.h) * scale) - 3;
    int line_columns = 0;
    for (int c = x0; c < x1; ++c) {
      // where the ramp y = x crosses this column's centre, as a device row
      const double xv = p.x.lo + ((c + 0.5) / scale - p.plot.x) / p.plot.w * p.x.span();
      const double row = p.py(xv) * scale;
      if (row < y0 + 4 * scale || row > y1 - 4 * scale) continue;
      int darkest = -1;
      int darkest_sum = 3 * 255;
      for (int r = y0; r < y1; ++r) {
        const std::uint32_t px = img.at(c, r);
        const double off = std::fabs(r + 0.5 - row);
        // the line is 1.5 px wide, drawn with antialiasing, and slanted at 45 degrees or less
        if (off > 2.5 * scale) {
          INFO("dpi " << dpi << " column " << c << " row " << r << " expected line at " << row);
          REQUIRE(px == white);
        }
        const int sum = static_cast<int>((px >> 16) + ((px >> 8) & 0xff) + (px & 0xff));
        if (sum < darkest_sum) darkest_sum = sum, darkest = r;
      }
      INFO("dpi " << dpi << " column " << c << " expected line at row " << row);
      REQUIRE(darkest >= 0);
      CHECK(std::fabs(darkest + 0.5 - row) <= 1.0 * scale);
      // the darkest pixel is the series' blue
      const std::uint32_t px = img.at(c, darkest);
      CHECK((px & 0xff) > (px >> 16));
      ++line_columns;
    }
    CHECK(line_columns > 200 * scale);
  }
}

TEST_CASE("one spike among a million points shows in the PNG") {
  const std::size_t n = 1'000'000;
  std::vector<double> x(n), y(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) x[i] = static_cast<double>(i) * 1e-3;
  const std::size_t spike = 612'345;
  y[spike] = 1;
  const Figure f = single(values(x), values(y));
  const Page page{600, 300, 96};
  const Image img = read_png(render(f, page, Format::png));
  const PanelLayout p = layout(f, page).at(0);
  // the pixels on the way up to the spike, in its column, are drawn
  const int c = static_cast<int>(std::floor(p.px(x[spike])));
  const int top = static_cast<int>(p.py(1.0)), base = static_cast<int>(p.py(0.0));
  int drawn = 0;
  for (int r = top + 2; r < base - 2; ++r) drawn += img.at(c, r) != white;
  CHECK(drawn >= (base - top - 4) * 9 / 10);
}

TEST_CASE("SVG output is the same bytes every time and carries no date") {
  std::vector<double> x, y;
  for (int i = 0; i < 50; ++i) x.push_back(i), y.push_back(std::sin(i * 0.2));
  Figure f = single(values(x), values(y));
  f.title = "same every time";
  const std::string a = render(f, Page{}, Format::svg), b = render(f, Page{}, Format::svg);
  CHECK(a == b);
  CHECK(a.rfind("<?xml", 0) == 0);
  CHECK(a.find("width=\"800px\"") != std::string::npos);
  CHECK(a.find("<text") == std::string::npos); // text is drawn as paths, not set in a font
  CHECK(a.find("font") == std::string::npos);
}

TEST_CASE("PDF output is a PDF page") {
  const Figure f = single(values({0, 1, 2}), values({0, 1, 0}));
  const std::string pdf = render(f, Page{}, Format::pdf);
  CHECK(pdf.rfind("%PDF-", 0) == 0);
  CHECK(pdf.find("%%EOF") != std::string::npos);
}

TEST_CASE("layout: panels share x, stack top to bottom, paths get equal scale") {
  Figure f = single(values({0, 10}), values({0, 1}));
  f.panels.push_back(f.panels[0]);
  auto l = layout(f, Page{});
  REQUIRE(l.size() == 2);
  CHECK(l[0].x.lo == l[1].x.lo);
  CHECK(l[0].x.hi == l[1].x.hi);
  CHECK(l[0].plot.y + l[0].plot.h < l[1].plot.y);
  CHECK(l[0].plot.x == l[1].plot.x);
  Figure path = single(values({0, 4}), values({0, 1}));
  path.panels[0].equal_scale = true;
  const auto q = layout(path, Page{}).at(0);
  CHECK(q.x.span() / q.plot.w == doctest::Approx(q.y.span() / q.plot.h));
  CHECK(q.x.lo <= 0);
  CHECK(q.x.hi >= 4);
  CHECK(q.y.lo <= 0);
  CHECK(q.y.hi >= 1);
}
