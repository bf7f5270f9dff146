# Does what .ci/run does (./skyscape.sh test: native and web builds, unit tests natively and
# under Node, desktop end-to-end under Xvfb, the page in headless Chrome), on GitHub's Ubuntu.
name: ci
on:
  push:
  pull_request:
jobs:
  test:
    runs-on: ubuntu-24.04
    timeout-minutes: 60
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-node@v4
        with:
          node-version: 20
          cache: npm
      - uses: mymindstorm/setup-emsdk@v14
        with:
          version: 3.1.6  # the version Debian 12 ships; the code also builds with newer ones
      - name: Test
        env:
          CHROMIUM: /usr/bin/google-chrome  # preinstalled on the runner; no browser download
        run: ./skyscape.sh test
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: screenshots-and-logs
          path: |
            build/native/e2e
            build/web/e2e
            build/image-e2e
            build/replay-e2e
            build/test-logs
