# lsnav on Debian 12: the same install script as the README and CI, then a Release build.
FROM debian:12
WORKDIR /lsnav
COPY . .
RUN ./scripts/install-deps.sh && ./scripts/build.sh && rm -rf /var/lib/apt/lists/*
ENV PATH=/lsnav/build/bin:$PATH
# The learner's run directory; mount a volume here to keep checkpoints.
VOLUME /runs
