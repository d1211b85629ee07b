#include "suite/suite_report_page.h"

namespace quatview {

const char* const kSuiteReportStyle = R"css(
:root { --fail: #b3261e; --error: #7a2ea0; --new: #8a5a00; --pass: #1e6b34; --line: #d0d4da; color-scheme: light; }
* { box-sizing: border-box; }
body { margin: 0; font: 15px/1.45 system-ui, sans-serif; color: #1b1f24; background: #f6f7f9; }
header, main { max-width: 1280px; margin: 0 auto; padding: 0 16px; }
h1 { font-size: 1.4em; margin: 16px 0 4px; }
h2 { font-size: 1.1em; margin: 0; display: flex; gap: 8px; align-items: center; flex-wrap: wrap; }
code { font: 0.92em ui-monospace, monospace; overflow-wrap: anywhere; }
.badge { display: inline-block; padding: 1px 8px; border-radius: 10px; color: #fff; font-size: 0.85em; font-weight: 600; }
.badge.fail { background: var(--fail); } .badge.error { background: var(--error); }
.badge.new { background: var(--new); } .badge.pass { background: var(--pass); }
.summary { margin: 4px 0 8px; }
nav ol { list-style: none; padding: 0; margin: 8px 0; display: flex; flex-wrap: wrap; gap: 4px 12px; }
nav a { text-decoration: none; border-left: 4px solid var(--line); padding-left: 4px; color: inherit; }
nav a.fail { border-color: var(--fail); } nav a.error { border-color: var(--error); }
nav a.new { border-color: var(--new); } nav a.pass { border-color: var(--pass); }
.keys { font-size: 0.9em; color: #444; margin: 0 0 12px; }
.keys kbd { font: 0.9em ui-monospace, monospace; border: 1px solid #b8bcc2; border-radius: 3px; padding: 0 4px; background: #fff; }
.case { background: #fff; border: 1px solid var(--line); border-left: 6px solid var(--line); border-radius: 6px;
        padding: 12px 14px; margin: 0 0 14px; scroll-margin-top: 8px; }
.case[data-verdict=fail] { border-left-color: var(--fail); } .case[data-verdict=error] { border-left-color: var(--error); }
.case[data-verdict=new] { border-left-color: var(--new); } .case[data-verdict=pass] { border-left-color: var(--pass); }
.case.current { outline: 3px solid #2f6fdf; outline-offset: 2px; }
.case:focus { outline: 3px solid #2f6fdf; }
.facts, .message { margin: 4px 0; }
.message { white-space: pre-wrap; overflow-wrap: anywhere; font: 0.92em ui-monospace, monospace; color: #5a1a14; }
.viewbar { display: flex; gap: 4px; margin: 8px 0; }
.viewbar button { font: inherit; font-size: 0.9em; padding: 2px 10px; border: 1px solid #9aa0a8; background: #fff; border-radius: 4px; cursor: pointer; }
.frames button { font: inherit; font-size: 0.9em; padding: 1px 8px; margin-left: 4px; border: 1px solid #9aa0a8; background: #fff; border-radius: 4px; cursor: pointer; }
.viewbar button[aria-pressed=true] { background: #1b1f24; color: #fff; border-color: #1b1f24; }
.viewbar button:focus-visible { outline: 2px solid #2f6fdf; outline-offset: 1px; }
.side { display: grid; grid-template-columns: repeat(3, minmax(0, 1fr)); gap: 10px; }  /* expected, actual, diff */
@media (max-width: 600px) { .side { grid-template-columns: minmax(0, 1fr); } }
figure { margin: 0; }
figcaption { font-size: 0.85em; color: #444; }
img { display: block; max-width: 100%; height: auto; background: repeating-conic-gradient(#e4e6e9 0 25%, #fff 0 50%) 0 0 / 16px 16px; }
.side img { width: 100%; image-rendering: pixelated; }  /* a small render enlarged, its pixels kept sharp */
.stage { position: relative; display: inline-block; width: min(100%, 640px); user-select: none; }
.stage img { width: 100%; image-rendering: pixelated; }
.stage img.over { position: absolute; left: 0; top: 0; width: 100%; height: 100%; }
.slider .stage { cursor: ew-resize; touch-action: none; }
.slider .stage img.over { clip-path: inset(0 calc(100% - var(--split, 50%)) 0 0); }
.slider .line { position: absolute; top: 0; bottom: 0; left: var(--split, 50%); width: 2px; margin-left: -1px; background: #2f6fdf; pointer-events: none; }
.slider label, .flicker p { display: flex; align-items: center; gap: 8px; font-size: 0.9em; margin: 6px 0 0; }
.slider input { width: min(480px, 60vw); }
.flicker .stage img.over[hidden] { display: none; }
[hidden] { display: none !important; }
)css";

// Everything the page does: one table of keys (shown on the page and handled), the views of a case.
const char* const kSuiteReportScript = R"js(
"use strict";
(function () {
  const cases = Array.from(document.querySelectorAll("section.case"));
  let current = -1;
  function select(i) {
    if (!cases.length) return;
    i = Math.max(0, Math.min(cases.length - 1, i));
    if (current >= 0) cases[current].classList.remove("current");
    current = i;
    cases[i].classList.add("current");
    cases[i].focus({ preventScroll: true });
    cases[i].scrollIntoView({ block: "start" });
  }
  function show(section, view) {
    if (!section || !section.querySelector(".view." + view)) return;
    section.dataset.view = view;
    for (const b of section.querySelectorAll(".viewbar button")) b.setAttribute("aria-pressed", String(b.dataset.view === view));
    for (const v of section.querySelectorAll(".view")) v.hidden = !v.classList.contains(view);
  }
  function setSplit(stage, percent) {
    percent = Math.max(0, Math.min(100, percent));
    stage.style.setProperty("--split", percent + "%");
    const range = stage.closest(".slider").querySelector("input[type=range]");
    if (range) range.value = String(Math.round(percent));
  }
  function here() { return cases[current >= 0 ? current : 0]; }
  // A sequence case: frame i's images put in every view (a view of a key the frame lacks is hidden).
  function showFrame(section, i) {
    if (!section || !section.dataset.frames) return;
    const frames = JSON.parse(section.dataset.frames);
    i = Math.max(0, Math.min(frames.length - 1, i));
    section.dataset.frame = String(i);
    for (const img of section.querySelectorAll("img[data-image]")) {
      const url = frames[i].images[img.dataset.image];
      const holder = img.closest("figure") || img;
      holder.hidden = !url;
      if (!url) continue;
      img.setAttribute("src", url);
      const link = img.closest("a");
      if (link) link.setAttribute("href", url);
    }
    section.querySelector(".frame-index").textContent = String(i);
    section.querySelector(".frame-value").textContent = frames[i].value ? "(" + frames[i].value + ")" : "";
  }
  function stepFrame(section, step) {
    if (section && section.dataset.frames) showFrame(section, parseInt(section.dataset.frame, 10) + step);
  }
  const keys = [
    { keys: ["j", "ArrowDown"], shown: "j / \u2193", action: "next case", run: () => select(current + 1) },
    { keys: ["k", "ArrowUp"], shown: "k / \u2191", action: "previous case", run: () => select(current - 1) },
    { keys: ["1"], shown: "1", action: "side by side", run: () => show(here(), "side") },
    { keys: ["2"], shown: "2", action: "slider (actual left of the line, expected right)", run: () => show(here(), "slider") },
    { keys: ["3"], shown: "3", action: "flicker (expected and actual alternating)", run: () => show(here(), "flicker") },
    { keys: [",", "."], shown: ", / .", action: "previous / next frame of a sequence", run: (key) => stepFrame(here(), key === "." ? 1 : -1) },
    { keys: ["[", "]"], shown: "[ / ]", action: "move the slider's line", run: (key) => {
        const stage = here() && here().querySelector(".slider .stage");
        if (stage) setSplit(stage, parseFloat(getComputedStyle(stage).getPropertyValue("--split") || "50") + (key === "]" ? 10 : -10));
      } },
  ];
  const list = document.getElementById("keys");
  if (list) {
    list.textContent = "Keys: ";
    keys.forEach((k, n) => {
      const kbd = document.createElement("kbd");
      kbd.textContent = k.shown;
      list.append(n ? ", " : "", kbd, " " + k.action);
    });
  }
  document.addEventListener("keydown", (e) => {
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    const tag = e.target && e.target.tagName;
    if (tag === "INPUT" || tag === "TEXTAREA" || tag === "SELECT") return;
    const k = keys.find((k) => k.keys.includes(e.key));
    if (!k) return;
    e.preventDefault();
    k.run(e.key);
  });
  cases.forEach((section, i) => {
    section.addEventListener("focusin", () => {
      if (current >= 0) cases[current].classList.remove("current");
      current = i;
      section.classList.add("current");
    });
    for (const b of section.querySelectorAll(".viewbar button")) b.addEventListener("click", () => show(section, b.dataset.view));
    for (const b of section.querySelectorAll(".frames button")) b.addEventListener("click", () => stepFrame(section, parseInt(b.dataset.step, 10)));
    if (section.dataset.frames) showFrame(section, parseInt(section.dataset.frame, 10));
    const stage = section.querySelector(".slider .stage");
    if (stage) {
      const drag = (e) => {
        const r = stage.getBoundingClientRect();
        if (r.width > 0) setSplit(stage, ((e.clientX - r.left) / r.width) * 100);
      };
      // preventDefault: a press on an image would otherwise start dragging the image itself.
      stage.addEventListener("pointerdown", (e) => { e.preventDefault(); stage.setPointerCapture(e.pointerId); drag(e); });
      stage.addEventListener("dragstart", (e) => e.preventDefault());
      stage.addEventListener("pointermove", (e) => { if (stage.hasPointerCapture(e.pointerId)) drag(e); });
      section.querySelector(".slider input").addEventListener("input", (e) => setSplit(stage, parseFloat(e.target.value)));
    }
    const pause = section.querySelector(".flicker button");
    if (pause) pause.addEventListener("click", () => pause.setAttribute("aria-pressed", String(pause.getAttribute("aria-pressed") !== "true")));
  });
  // One clock for every flicker view on show: expected and actual alternate twice a second.
  setInterval(() => {
    for (const view of document.querySelectorAll(".view.flicker:not([hidden])")) {
      if (view.querySelector("button").getAttribute("aria-pressed") === "true") continue;
      const over = view.querySelector("img.over");
      over.hidden = !over.hidden;
      view.querySelector(".showing").textContent = over.hidden ? "expected" : "actual";
    }
  }, 500);
  const target = location.hash && document.getElementById(decodeURIComponent(location.hash.slice(1)));
  if (target && cases.includes(target)) select(cases.indexOf(target));
})();
)js";

}  // namespace quatview
