# lsnav on Debian 12 in two stages. The build stage uses the project's install script,
# as the README and CI do; the runtime stage has only the runtime libraries
# (deploy/runtime-packages.txt), the executables, the configs, the maps and deploy/.
FROM debian:12 AS build
WORKDIR /lsnav
COPY . .
RUN ./scripts/install-deps.sh && ./scripts/build.sh

FROM debian:12-slim AS runtime
COPY deploy/runtime-packages.txt /tmp/
RUN apt-get update \
 && grep -v '^#' /tmp/runtime-packages.txt | xargs apt-get install -y --no-install-recommends \
 && rm -rf /var/lib/apt/lists/* /tmp/runtime-packages.txt
WORKDIR /lsnav
COPY --from=build /lsnav/build/bin/lsnav /lsnav/build/bin/lsnav-actor /lsnav/build/bin/lsnav-learner /usr/local/bin/
COPY --from=build /lsnav/configs configs
COPY --from=build /lsnav/models models
COPY --from=build /lsnav/deploy deploy
# The learner's run directory; mount a volume here to keep checkpoints.
VOLUME /runs
ENTRYPOINT ["/lsnav/deploy/node.sh"]
