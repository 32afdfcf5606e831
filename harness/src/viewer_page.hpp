#pragma once
// The replay page template, generated at build time by viewer/build.mjs (three.js, uPlot and viewer/src
// bundled into one inline script). `harness view` fills its @TITLE@ and @DATA@ placeholders.
namespace harness {

const char* viewerPageTemplate();

}  // namespace harness
