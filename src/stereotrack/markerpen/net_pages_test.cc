#include "stereotrack/markerpen/net_pages.h"

#include <gtest/gtest.h>

#include <iostream>
#include <map>

#include "stereotrack/markerpen/net_drawing.h"
#include "stereotrack/util/error.h"

namespace stereotrack::sim {
namespace {

bool Inside(const Eigen::Vector2d& x, const Eigen::Vector2d& area) {
  return x.x() >= 0 && x.y() >= 0 && x.x() <= area.x() && x.y() <= area.y();
}

// How many of the faces' outlines on `page` have both a and b among their vertices.
int FacesWithEdge(const NetPages& pages,
                  int page,
                  const Eigen::Vector2d& a,
                  const Eigen::Vector2d& b) {
  int count = 0;
  for (size_t f = 0; f < pages.outlines.size(); ++f) {
    if (pages.face_page[f] != page) continue;
    bool has_a = false, has_b = false;
    for (const Eigen::Vector2d& v : pages.outlines[f]) {
      has_a = has_a || (v - a).norm() < 1e-6;
      has_b = has_b || (v - b).norm() < 1e-6;
    }
    count += has_a && has_b;
  }
  return count;
}

// The 25 mm truncated icosahedron on A4 and on Letter, and a 40 mm one (several pieces to a
// page): every face once, at true size, on its page, no two overlapping; each fold joins two
// faces; each cut edge's two sides carry one number, and one of them a tab that overlaps no face.
TEST(NetPages, LaysTheBodyOutOnPagesAtTrueSize) {
  for (const auto& [edge_mm, paper, most_pages] : {std::make_tuple(25.0, "a4", 2),
                                                   std::make_tuple(25.0, "letter", 2),
                                                   std::make_tuple(40.0, "a4", 6)}) {
    const Polyhedron body = TruncatedIcosahedron(edge_mm);
    const Eigen::Vector2d area = PaperByName(paper).PrintableArea();
    NetPagesOptions options;
    options.area_mm = area;
    const NetPages pages = LayOutNetOnPages(body, options);
    ASSERT_EQ(pages.faces.size(), body.faces.size());
    EXPECT_LE(pages.page_count, most_pages) << edge_mm << " mm on " << paper;
    for (size_t f = 0; f < body.faces.size(); ++f) {
      const Eigen::Matrix2d gram = pages.faces[f].linear * pages.faces[f].linear.transpose();
      EXPECT_TRUE(gram.isApprox(Eigen::Matrix2d::Identity(), 1e-12));
      for (const Eigen::Vector2d& v : pages.outlines[f])
        EXPECT_TRUE(Inside(v, area)) << v.transpose();
      for (size_t g = f + 1; g < body.faces.size(); ++g) {
        if (pages.face_page[f] != pages.face_page[g]) continue;
        EXPECT_FALSE(ConvexPolygonsOverlap(pages.outlines[f], pages.outlines[g])) << f << " " << g;
      }
    }
    std::map<int, int> sides, tabs, marks;
    int folds = 0;
    for (const NetPages::Edge& e : pages.edges) {
      EXPECT_NEAR((e.b - e.a).norm(), edge_mm, 1e-9);
      if (e.label == 0) {
        EXPECT_EQ(FacesWithEdge(pages, e.page, e.a, e.b), 2);
        ++folds;
      } else {
        EXPECT_EQ(FacesWithEdge(pages, e.page, e.a, e.b), 1);
        ++sides[e.label];
      }
    }
    // A spanning forest of 32 faces in `piece_count` trees has 32 - pieces folds; 90 edges.
    EXPECT_EQ(folds, 32 - pages.piece_count);
    EXPECT_EQ(sides.size(), 90u - folds);
    for (const auto& [label, count] : sides) EXPECT_EQ(count, 2) << label;
    for (size_t t = 0; t < pages.tabs.size(); ++t) {
      for (size_t u = t + 1; u < pages.tabs.size(); ++u) {
        if (pages.tabs[t].page != pages.tabs[u].page) continue;
        EXPECT_FALSE(ConvexPolygonsOverlap(pages.tabs[t].outline, pages.tabs[u].outline))
            << pages.tabs[t].label << " " << pages.tabs[u].label;
      }
    }
    for (const NetPages::Tab& tab : pages.tabs) {
      ++tabs[tab.label];
      for (const Eigen::Vector2d& v : tab.outline) EXPECT_TRUE(Inside(v, area));
      for (size_t f = 0; f < body.faces.size(); ++f) {
        if (pages.face_page[f] != tab.page) continue;
        EXPECT_FALSE(ConvexPolygonsOverlap(tab.outline, pages.outlines[f])) << tab.label;
      }
    }
    for (const NetPages::Mark& mark : pages.marks) {
      ++marks[mark.label];
      EXPECT_TRUE(Inside(mark.at, area));
    }
    int slits = 0;
    for (const auto& [label, count] : sides) {
      std::vector<const NetPages::Edge*> both;
      for (const NetPages::Edge& e : pages.edges) {
        if (e.label == label) both.push_back(&e);
      }
      ASSERT_EQ(both.size(), 2u);
      const bool slit =
          both[0]->page == both[1]->page &&
          ((both[0]->a - both[1]->a).norm() < 1e-6 || (both[0]->b - both[1]->b).norm() < 1e-6);
      slits += slit;
      EXPECT_EQ(tabs[label], slit ? 0 : 1) << "cut edge " << label;
      EXPECT_EQ(marks[label], slit ? 0 : 2) << "cut edge " << label;
    }
    std::cout << edge_mm << " mm on " << paper << ": " << pages.page_count << " pages, "
              << pages.piece_count << " pieces, " << sides.size() << " cut edges of which " << slits
              << " slits\n";
  }
}

// The smaller bodies fit one A4 page in one piece: only folds inside, tabs round the outline.
TEST(NetPages, KeepsASmallBodyInOnePiece) {
  for (const Polyhedron& body : {Dodecahedron(25), Cube(25)}) {
    NetPagesOptions options;
    options.area_mm = PaperByName("A4").PrintableArea();
    const NetPages pages = LayOutNetOnPages(body, options);
    EXPECT_EQ(pages.page_count, 1);
    EXPECT_EQ(pages.piece_count, 1);
    EXPECT_FALSE(pages.tabs.empty());
  }
}

TEST(NetPages, RefusesAFaceLargerThanThePage) { EXPECT_THROW(LayOutNetOnPages(Cube(300)), Error); }

}  // namespace
}  // namespace stereotrack::sim
