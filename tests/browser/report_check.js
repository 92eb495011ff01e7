// Appended to a copy of a tailsim report by tests/report_browser_test.cpp, then run by
// headless Chromium: after the page and every image have loaded, it writes what a reader
// would meet into a <pre id="browser-check"> element as JSON, for the test to parse from
// Chromium's --dump-dom output. Test-only: the reports themselves carry no scripts.
window.addEventListener('load', async () => {
  // Every figure, lazy or not, is fetched and its size read (the load event; decode() of a
  // PNG runs off the main thread, outside headless Chromium's virtual time, and would let
  // the DOM be dumped before it settles).
  const images = [...document.images];
  for (const i of images) i.loading = 'eager';
  await Promise.all(images.map((i) => i.complete ? null : new Promise((done) => {
    i.addEventListener('load', done, {once: true});
    i.addEventListener('error', done, {once: true});
  })));
  const broken = images.filter((i) => !(i.complete && i.naturalWidth > 0))
                     .map((i) => i.getAttribute('src'));
  const width = document.documentElement.clientWidth;
  // Elements reaching past the right edge, other than inside a scrolling table box.
  const overflowing = [...document.querySelectorAll('body *')]
                          .filter((e) => !e.closest('.wide') && e.getBoundingClientRect().right > width + 1)
                          .slice(0, 5)
                          .map((e) => e.tagName + (e.id ? '#' + e.id : ''));
  const verdict = document.getElementById('verdict');
  const box = verdict ? verdict.getBoundingClientRect() : null;
  const result = {
    images: images.length,
    broken: broken,
    page_scroll_width: document.documentElement.scrollWidth,
    viewport_width: width,
    viewport_height: window.innerHeight,
    overflowing: overflowing,
    verdict_top: box ? box.top : -1,
    verdict_bottom: box ? box.bottom : -1,
    verdict_text: verdict ? verdict.innerText : '',
    contents_links: document.querySelectorAll('nav a').length,
  };
  const pre = document.createElement('pre');
  pre.id = 'browser-check';
  pre.textContent = JSON.stringify(result);
  document.body.appendChild(pre);
});
