# ClusterFuzzLite / OSS-Fuzz style build image for pqh's libFuzzer targets.
FROM gcr.io/oss-fuzz-base/base-builder
RUN apt-get update && apt-get install -y --no-install-recommends \
      cmake make libcgal-dev libgmp-dev libmpfr-dev libeigen3-dev libqhull-dev \
      nlohmann-json3-dev zip
COPY . $SRC/pqh
WORKDIR $SRC/pqh
COPY .clusterfuzzlite/build.sh $SRC/
