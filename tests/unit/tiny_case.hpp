#pragma once
// The smallest valid case the parser tests start from: a 2-D box of water. kTinyHead ends in the
// [sph] table, so a test can add [sph] keys after it; kTinyCase adds the fluid block.
#include <string>

namespace seiche::test {

inline const std::string kTinyHead = R"([case]
dimension = 2
end_time = 0.5

[fluid]
density = 1000.0
max_speed = 2.0

[sph]
dp = 0.05
)";

inline const std::string kTinyCase = kTinyHead + R"(
[[geometry]]
shape = "box"
kind = "fluid"
min = [0.0, 0.0]
max = [0.5, 0.5]
)";

}  // namespace seiche::test
