// fuzz_encode_seed IN.txt OUT.bin: turns a qhull point file into the byte encoding of codec.h, so
// the corpus families seed the geometric fuzz targets (corpus/make calls it). Points beyond the
// codec's limits (d > 6, n > 24) are refused: the fuzz targets would never see them.
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

#include "codec.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: fuzz_encode_seed IN.txt OUT.bin\n");
    return 2;
  }
  std::ifstream in(argv[1], std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const pqh::PointFile file = pqh::parse_qhull(text);
  if (!file.outcome.is_ok()) {
    std::fprintf(stderr, "fuzz_encode_seed: %s: %s\n", argv[1], file.outcome.message.c_str());
    return 2;
  }
  const pqh::fuzz::CodecLimits limits;
  if (file.points.rows() > limits.max_dimension || file.points.cols() > limits.max_points) {
    std::fprintf(stderr, "fuzz_encode_seed: %s: %ldx%ld exceeds the codec's 6 x 24\n", argv[1],
                 static_cast<long>(file.points.rows()), static_cast<long>(file.points.cols()));
    return 2;
  }
  const auto bytes = pqh::fuzz::encode_points(file.points, limits);
  std::ofstream out(argv[2], std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  return out ? 0 : 2;
}
