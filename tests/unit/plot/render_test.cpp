// The renderer: a ramp drawn to PNG lands on the pixel rows the axes say, with background
// elsewhere; a spike among a million points is drawn; SVG is the same bytes every time.
#include <doctest/doctest.h>

#include <cairo.h>
#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>

#include "rig/plot/font.hpp"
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
  p.series.push_back({"y", std::move(x), std::move(y), palette(0), Dash::solid});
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
    const PanelLayout p = layout(f, page).panels.at(0);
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
  const PanelLayout p = layout(f, page).panels.at(0);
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
  auto l = layout(f, Page{}).panels;
  REQUIRE(l.size() == 2);
  CHECK(l[0].x.lo == l[1].x.lo);
  CHECK(l[0].x.hi == l[1].x.hi);
  CHECK(l[0].plot.y + l[0].plot.h < l[1].plot.y);
  CHECK(l[0].plot.x == l[1].plot.x);
  Figure path = single(values({0, 4}), values({0, 1}));
  path.panels[0].equal_scale = true;
  const auto q = layout(path, Page{}).panels.at(0);
  CHECK(q.x.span() / q.plot.w == doctest::Approx(q.y.span() / q.plot.h));
  CHECK(q.x.lo <= 0);
  CHECK(q.x.hi >= 4);
  CHECK(q.y.lo <= 0);
  CHECK(q.y.hi >= 1);
}

namespace {

bool inside(const Rect& in, const Rect& out) {
  return in.x >= out.x && in.y >= out.y && in.x + in.w <= out.x + out.w + 1e-9 && in.y + in.h <= out.y + out.h + 1e-9;
}

// the width of text as drawn: 12 px tick and legend text, 11 px markers, 13 px axis labels
double width(const std::string& text, double size) { return text_width_em(text) * size; }

} // namespace

TEST_CASE("a long title, y label and x label are cut to stay inside their places") {
  std::string long_text;
  for (int i = 0; i < 40; ++i) long_text += fmt::format("leg{}_theta{}, ", i % 4, i);
  long_text += "[rad]";
  Figure f = single(values({0, 1}), values({0, 1}));
  f.title = long_text;
  f.x_label = long_text;
  f.panels[0].y_label = long_text;
  f.panels.push_back(f.panels[0]);
  for (const Page page : {Page{800, 600, 96}, Page{300, 200, 96}}) {
    const FigureLayout l = layout(f, page);
    INFO("page " << page.width_px << "x" << page.height_px);
    CHECK(l.title.ends_with("\u2026"));
    CHECK(width(l.title, 16) <= page.width_px - 24);
    CHECK(width(l.x_label, 13) <= l.panels.back().plot.w);
    for (const auto& p : l.panels) {
      CHECK(p.y_label.ends_with("\u2026"));
      CHECK(width(p.y_label, 13) <= p.plot.h);
    }
  }
  // text that fits is kept whole
  f.title = "short";
  CHECK(layout(f, Page{}).title == "short");
}

TEST_CASE("event labels stay inside the top panel's width and never overlap, stacked when close") {
  std::vector<double> x, y;
  for (int i = 0; i <= 100; ++i) x.push_back(i * 0.1), y.push_back(std::sin(i * 0.1));
  Figure f = single(values(x), values(y));
  // close together in the middle, and right at the right edge
  for (double at : {5.0, 5.05, 5.1, 9.9, 9.95, 10.0}) f.events.push_back({at, fmt::format("state={:.2f}", at)});
  const FigureLayout l = layout(f, Page{600, 400, 96});
  const auto& top = l.panels.front();
  CHECK(l.event_labels.size() == f.events.size());
  for (std::size_t i = 0; i < l.event_labels.size(); ++i) {
    const auto& a = l.event_labels[i];
    const Rect ra{a.x, a.baseline - 11 * cap_height_em, width(a.text, 11), 11 * cap_height_em};
    INFO("label '" << a.text << "' at " << a.x);
    CHECK(ra.x >= top.plot.x);
    CHECK(ra.x + ra.w <= top.plot.x + top.plot.w);
    CHECK(ra.y >= (l.title.empty() ? 0.0 : 28.0)); // inside the page, under the title
    CHECK(a.baseline < top.plot.y);
    for (std::size_t j = 0; j < i; ++j) {
      const auto& b = l.event_labels[j];
      const Rect rb{b.x, b.baseline - 11 * cap_height_em, width(b.text, 11), 11 * cap_height_em};
      const bool apart = ra.x >= rb.x + rb.w || rb.x >= ra.x + ra.w || ra.y >= rb.y + rb.h || rb.y >= ra.y + ra.h;
      CHECK(apart);
    }
  }
  // the PNG shows nothing right of the frame in the band above the panel
  const Image img = read_png(render(f, Page{600, 400, 96}, Format::png));
  for (int r = 0; r < static_cast<int>(top.plot.y) - 1; ++r)
    for (int c = static_cast<int>(top.plot.x + top.plot.w) + 2; c < img.width; ++c) {
      INFO("row " << r << " column " << c);
      REQUIRE(img.at(c, r) == white);
    }
}

TEST_CASE("a legend of many series fits its plot area: columns, then +N more") {
  for (const std::size_t n : {std::size_t{3}, std::size_t{12}, std::size_t{41}}) {
    for (const Page page : {Page{800, 600, 96}, Page{400, 300, 96}}) {
      Figure f;
      Panel p;
      for (std::size_t k = 0; k < n; ++k)
        p.series.push_back({fmt::format("column_{}", k), values({0, 1}), values({0, double(k)}), palette(k), dash_of(k, false)});
      f.panels.push_back(std::move(p));
      const auto pl = layout(f, page).panels.at(0);
      const auto& l = pl.legend;
      INFO(n << " series on " << page.width_px << "x" << page.height_px);
      REQUIRE(l.box.w > 0);
      CHECK(inside(l.box, pl.plot));
      CHECK(l.series.size() + l.more == n);
      CHECK(l.labels.size() == l.series.size());
      // every place is inside the box
      const std::size_t places = l.series.size() + (l.more > 0);
      const auto columns = (places + static_cast<std::size_t>(l.rows) - 1) / static_cast<std::size_t>(l.rows);
      CHECK(l.column_w * static_cast<double>(columns) <= l.box.w + 1e-9);
      CHECK(17.0 * l.rows - 5 + 12 <= l.box.h + 1e-9);
      if (n == 3) CHECK((l.more == 0 && l.rows == 3));
    }
  }
  // at 800x600 sixty short labels fit, in columns
  Figure f;
  Panel p;
  for (std::size_t k = 0; k < 60; ++k) p.series.push_back({fmt::format("c{}", k), values({0, 1}), values({0, 1}), palette(k)});
  f.panels.push_back(std::move(p));
  const auto l = layout(f, Page{}).panels.at(0).legend;
  CHECK(l.more == 0);
  CHECK(l.rows < 60);
}

TEST_CASE("a series of one point is drawn as a marker inside a range around it") {
  const Figure f = single(values({2.5}), values({12.6}));
  const Page page{400, 300, 96};
  const auto p = layout(f, page).panels.at(0);
  CHECK(p.x.lo < 2.5);
  CHECK(p.x.hi > 2.5);
  CHECK(p.y.lo < 12.6);
  CHECK(p.y.hi > 12.6);
  CHECK(p.x_ticks.values.size() >= 2);
  CHECK(p.y_ticks.values.size() >= 2);
  const Image img = read_png(render(f, page, Format::png));
  const int cx = static_cast<int>(p.px(2.5)), cy = static_cast<int>(p.py(12.6));
  int blue = 0;
  for (int r = cy - 3; r <= cy + 3; ++r)
    for (int c = cx - 3; c <= cx + 3; ++c) {
      const std::uint32_t px = img.at(c, r);
      blue += (px & 0xff) > 0x90 && (px >> 16) < 0x60;
    }
  CHECK(blue >= 12); // a dot about 6 px across, not a speck
}

TEST_CASE("legend labels that fit are never cut") {
  // the widest label sets the legend's width: it must not be cut by rounding
  for (const char* name : {"theta", "omega", "x_ref", "voltage", "leg0_wheel", "current", "omega_ref", "speed"}) {
    Figure f;
    Panel p;
    p.series.push_back({"a", values({0, 1}), values({0, 1}), palette(0)});
    p.series.push_back({name, values({0, 1}), values({0, 1}), palette(1)});
    f.panels.push_back(std::move(p));
    for (const Page page : {Page{800, 600, 96}, Page{400, 300, 96}}) {
      const auto l = layout(f, page).panels.at(0).legend;
      REQUIRE(l.labels.size() == 2);
      CHECK(l.labels[1] == name);
    }
  }
}

TEST_CASE("x tick labels keep apart and inside the page, even for long numbers") {
  for (const double t0 : {0.0, 1e6, 123456.789, -1e9}) {
    std::vector<double> x, y;
    for (int i = 0; i <= 100; ++i) x.push_back(t0 + i * 0.001), y.push_back(i * 1e-7);
    const Figure f = single(values(x), values(y));
    for (const Page page : {Page{800, 600, 96}, Page{400, 300, 96}, Page{150, 150, 96}}) {
      const auto p = layout(f, page).panels.at(0);
      const auto labels = tick_labels(p.x_ticks);
      INFO("t0 " << t0 << " page " << page.width_px);
      REQUIRE(labels.size() >= 2);
      double right_end = -1e300;
      for (std::size_t i = 0; i < labels.size(); ++i) {
        const double c = p.px(p.x_ticks.values[i]), half = width(labels[i], 12) / 2;
        INFO("label " << labels[i]);
        if (labels.size() > 2 || page.width_px >= 400) CHECK(c - half >= right_end); // apart from the one before
        CHECK(c + half <= page.width_px);
        right_end = c + half;
      }
    }
  }
}
