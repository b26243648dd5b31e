# One image for every component of the stack (Debian 12, the project's own bootstrap).
# docker-compose.yml runs one service per component from it.
FROM debian:bookworm
COPY . /opt/vtol-ftc
WORKDIR /opt/vtol-ftc
RUN tools/bootstrap.sh \
 && cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DVTOL_BUILD_BENCH=OFF \
 && cmake --build build -j "$(nproc)" \
 && rm -rf build/CMakeFiles
ENV VTOL_CONFIG_DIR=/opt/vtol-ftc/config \
    PATH=/opt/vtol-ftc/build/bin:$PATH
