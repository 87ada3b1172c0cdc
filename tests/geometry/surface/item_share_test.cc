#include "geometry/surface/item_share.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

namespace surfcap {
namespace {

// The blocks cover [0, n) once each, in order, and differ in size by at most one item.
TEST(ItemShare, BlocksCoverEveryItemOnce) {
  for (long n : {0L, 1L, 2L, 5L, 63001L, 1002001L, 3000000000L}) {
    for (int parts : {1, 2, 3, 7, 64}) {
      long previous = 0, smallest = n, largest = 0;
      EXPECT_EQ(ItemShare::BlockBegin(n, 0, parts), 0);
      for (int part = 0; part < parts; ++part) {
        const long begin = ItemShare::BlockBegin(n, part, parts),
                   end = ItemShare::BlockBegin(n, part + 1, parts);
        EXPECT_EQ(begin, previous);
        EXPECT_LE(begin, end);
        smallest = std::min(smallest, end - begin);
        largest = std::max(largest, end - begin);
        previous = end;
      }
      EXPECT_EQ(previous, n) << n << " items, " << parts << " parts";
      EXPECT_LE(largest - smallest, 1) << n << " items, " << parts << " parts";
    }
  }
}

// Without a run, ShareItems fills everything at once; with one, it hands over what the run asks.
TEST(ItemShare, EmptyShareFillsEverything) {
  std::vector<int> items(10, -1);
  ShareItems(ItemShare{}, items.data(), 10, [&](long begin, long end) {
    EXPECT_EQ(begin, 0);
    EXPECT_EQ(end, 10);
    for (long i = begin; i < end; ++i) items[i] = static_cast<int>(i);
  });
  for (int i = 0; i < 10; ++i) EXPECT_EQ(items[i], i);
  ItemShare share;
  share.run = [](long n, std::size_t bytes, void*, const std::function<void(long, long)>& fill) {
    EXPECT_EQ(bytes, sizeof(int));
    fill(n / 2, n);
  };
  long asked = -1;
  ShareItems(share, items.data(), 10, [&](long begin, long) { asked = begin; });
  EXPECT_EQ(asked, 5);
}

}  // namespace
}  // namespace surfcap
