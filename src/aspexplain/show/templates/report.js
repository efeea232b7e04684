// The report's script (inlined into the page by report.py): pick a step, see its links.
// Every link of the timeline is <g class="link K" data-from="P" data-to="C">, every box
// <g class="node" data-node="N">; a step's paragraph is <section id="step-N">.
// A long plan's links are not in the drawing but data in <script id="all-links"> (with the
// counts of stubs, <text class="count K" data-node="N">): only those of the boxes in view, and
// of the selected step, are made and put into the drawing, again after each scroll.
"use strict";
(() => {
  const timeline = document.getElementById("timeline");
  const svg = timeline.querySelector("svg");
  const store = document.getElementById("all-links");
  const lazy = store !== null;
  // a long plan's links go into a layer of their own (timeline.drawing), the others are drawn
  const layer = lazy ? timeline.querySelector(".link-layer .links") : svg.querySelector(".links");
  if (lazy) timeline.classList.add("layered");
  const detail = document.getElementById("detail");
  const boxes = Array.from(svg.querySelectorAll(".node"));
  const order = boxes.map((box) => box.dataset.node);
  const boxOf = new Map(boxes.map((box) => [box.dataset.node, box]));
  // a link is {kind, from, to, markup, element}: its element made when first needed
  const linksOf = new Map(order.map((node) => [node, []]));
  const countsOf = new Map(order.map((node) => [node, []]));
  if (lazy) {
    const data = JSON.parse(store.textContent);
    for (const [kind, from, to, markup, shape] of data.links) {
      const link = { kind, from, to, markup, shape, element: null };
      linksOf.get(from).push(link);
      linksOf.get(to).push(link);
    }
    for (const [node, markup] of data.counts) {
      countsOf.get(node).push({ kind: "count", markup, element: null });
    }
  } else {
    for (const element of svg.querySelectorAll(".link")) {
      const { kind, from, to } = element.dataset;
      const link = { kind, from, to, markup: null, shape: null, element };
      linksOf.get(from).push(link);
      linksOf.get(to).push(link);
    }
  }
  // the elements of `items`, those not made yet made at once from their markup
  const holder = layer.cloneNode(false);  // an SVG <g>, which parses markup as SVG
  function elements(items) {
    const unmade = items.filter((item) => item.element === null);
    if (unmade.length) {
      holder.innerHTML = unmade.map((item) => item.markup).join("");
      unmade.forEach((item, i) => { item.element = holder.children[i]; });
      for (const item of unmade) item.element.remove();
    }
    return items.map((item) => item.element);
  }
  // each box's middle on the drawing's x axis, in plan order (a Gantt chart's bars overlap)
  const middle = boxes.map((box) => {
    const rect = box.querySelector("rect");
    return Number(rect.getAttribute("x")) + Number(rect.getAttribute("width")) / 2;
  });
  const width = Number(svg.getAttribute("width"));

  let selected = null;
  let litNode = null;
  let lit = [];
  let litSet = new Set();

  // ---- drawing only what is in view (a long plan) ----
  let drawn = new Set();
  // the boxes whose middle lies within the part of the timeline in view, or a quarter of it
  // beyond either side, so that a short scroll finds them drawn
  // where the timeline is scrolled to, kept here so that nothing reads the layout after a change
  const view = { left: timeline.scrollLeft, span: timeline.clientWidth || 1200 };
  let scrolled = false;  // by this script, which has drawn what the new view shows
  function scrollTo(left) {
    const next = Math.max(0, Math.min(left, width - view.span));
    if (next === view.left) return;
    view.left = next;
    scrolled = true;
    timeline.scrollLeft = next;
  }
  function inView() {
    const left = view.left;
    const span = view.span;
    const nodes = [];
    for (let i = 0; i < middle.length; i++) {
      if (middle[i] >= left - span / 4 && middle[i] <= left + span * 1.25) nodes.push(order[i]);
    }
    return nodes;
  }

  function draw() {
    if (!lazy) return;
    const nodes = inView();
    const next = new Set();
    // all of the selected (and the hovered) step's links; of Init's and the goal's, thousands
    // in a long plan, those whose other end is in view
    const shown = new Set(nodes);
    for (const node of [selected, litNode]) {
      if (node === null) continue;
      const ends = node === "init" || node === "goal";
      for (const link of linksOf.get(node)) {
        if (!ends || shown.has(link.from === node ? link.to : link.from)) next.add(link);
      }
    }
    // Init's and the goal's links are drawn at their other ends, when those are in view; of
    // the links with the same picture (the stubs of one kind into one box: 2,000 D-links from
    // Init into a superfluous step of visitall p06, its count beside them), one
    const pictured = new Set();
    for (const item of next) pictured.add(item.shape);
    for (const node of nodes) {
      if (node === "init" || node === "goal") continue;
      for (const link of linksOf.get(node)) {
        if (!pictured.has(link.shape)) {
          pictured.add(link.shape);
          next.add(link);
        }
      }
      for (const count of countsOf.get(node)) next.add(count);
    }
    for (const item of drawn) if (!next.has(item)) item.element.remove();
    const added = [];
    for (const item of next) if (!drawn.has(item)) added.push(item);
    // E and causal links, then D-links, then the counts: as the server orders them
    added.sort((a, b) => rank(a) - rank(b));
    const made = elements(added);
    added.forEach((item, i) => { if (litSet.has(item)) made[i].classList.add("hl"); });
    layer.append(...made);
    drawn = next;
  }
  function rank(item) {
    return item.kind === "count" ? 2 : item.kind === "D" ? 1 : 0;
  }

  // highlight the links of `node` (null: none) and dim the others; whether it drew
  function light(node) {
    if (node === litNode) return false;
    litNode = node;
    for (const link of lit) link.element?.classList.remove("hl");
    lit = node === null ? [] : linksOf.get(node);
    litSet = new Set(lit);
    draw();  // which highlights the lit links it draws
    for (const link of lit) if (!lazy || drawn.has(link)) link.element.classList.add("hl");
    timeline.classList.toggle("focus", node !== null);
    return true;
  }

  const KINDS = { E: "E-link", D: "D-link", C: "causal link" };
  const LISTED = 200;  // links listed in the detail pane, at most, in and out each
  function linkList(title, links) {
    const heading = document.createElement("h4");
    heading.textContent = title;
    const list = document.createElement("ul");
    list.className = "detail-links";
    const kinds = { E: 0, D: 0, C: 0 };
    for (const link of links) kinds[link.kind] += 1;
    const listed = links.slice(0, LISTED);
    for (const [i, element] of elements(listed).entries()) {
      const item = document.createElement("li");
      item.className = listed[i].kind;
      item.textContent = element.querySelector("title").textContent;
      list.append(item);
    }
    if (links.length > listed.length) {  // Init's links in a long plan: thousands
      const more = document.createElement("li");
      more.className = "more";
      more.textContent = `and ${links.length - listed.length} more (their steps list them)`;
      list.append(more);
    }
    // shown (by the style) only when the filter hides that kind
    for (const [kind, count] of Object.entries(kinds)) {
      if (!count) continue;
      const note = document.createElement("li");
      note.className = "hidden-note " + kind;
      note.textContent = `${count} ${KINDS[kind]}${count === 1 ? "" : "s"} (hidden)`;
      list.append(note);
    }
    return links.length ? [heading, list] : [];
  }

  // the detail pane: the step's paragraph, then its links in and out
  function describe(node) {
    const heading = document.createElement("h2");
    heading.textContent = boxOf.get(node).querySelector("title").textContent;
    const parts = [heading];
    const section = sectionOf(node);
    if (section) {
      for (const part of section.querySelectorAll(".text, .causal-text, .notes")) {
        parts.push(part.cloneNode(true));
      }
    } else {
      const text = document.createElement("p");
      text.textContent = "Init has no paragraph of its own: its links are worded beside the " +
        "steps they reach.";
      parts.push(text);
    }
    const links = linksOf.get(node);
    parts.push(...linkList("Links in", links.filter((link) => link.to === node)));
    parts.push(...linkList("Links out", links.filter((link) => link.from === node)));
    detail.replaceChildren(...parts);
  }

  // ---- a long plan's paragraphs: data, put into the page a few at a time once it is shown ----
  const steps = document.getElementById("steps");
  const unplaced = document.getElementById("all-steps");
  const unplacedSections = unplaced ? JSON.parse(unplaced.textContent) : [];
  let placed = 0;
  // while the page is idle, a few sections at a time: a click, a hover or a key that comes
  // meanwhile never waits behind a batch of sections (with setTimeout, batches of 60 made
  // the first interactions after the load wait 200-400 ms on a 1,130-step plan)
  const PLACED_AT_ONCE = 10;
  function placeSome(deadline) {
    do {
      const until = Math.min(unplacedSections.length, placed + PLACED_AT_ONCE);
      steps.insertAdjacentHTML("beforeend", unplacedSections.slice(placed, until).join(""));
      placed = until;
    } while (placed < unplacedSections.length && deadline.timeRemaining() > 4);
    const section = selected === null ? null : document.getElementById("step-" + selected);
    section?.classList.add("selected");
    if (placed < unplacedSections.length) placeLater();
  }
  function placeLater() {
    if (window.requestIdleCallback) requestIdleCallback(placeSome, { timeout: 500 });
    else setTimeout(() => placeSome({ timeRemaining: () => 0 }), 0);
  }
  // a step's section, made from its markup when it is not in the page yet
  const sectionHolder = document.createElement("div");
  function sectionOf(node) {
    const section = document.getElementById("step-" + node);
    if (section || placed >= unplacedSections.length) return section;
    // in plan order, the goal's (when there is one) last
    const index = node === "goal" ? unplacedSections.length - 1 : Number(node);
    const markup = unplacedSections[index];
    if (markup === undefined || !markup.includes(`id="step-${node}"`)) return null;
    sectionHolder.innerHTML = markup;
    return sectionHolder.firstElementChild;
  }

  function reveal(node) {
    const at = middle[order.indexOf(node)];
    if (at < view.left + 40 || at > view.left + view.span - 40) scrollTo(at - view.span / 2);
  }

  function select(node, show) {
    if (selected !== null) {
      boxOf.get(selected).classList.remove("selected");
      document.getElementById("step-" + selected)?.classList.remove("selected");
    }
    selected = node;
    const box = boxOf.get(node);
    box.classList.add("selected");
    document.getElementById("step-" + node)?.classList.add("selected");
    if (show) reveal(node);
    if (!light(node)) draw();  // light draws, with the new selection, when the lit step changes
    describe(node);
    overview.paint();
  }

  svg.addEventListener("click", (event) => {
    const box = event.target.closest(".node");
    if (box) select(box.dataset.node, false);
  });
  svg.addEventListener("mouseover", (event) => {
    const box = event.target.closest(".node");
    light(box ? box.dataset.node : selected);
  });
  svg.addEventListener("mouseleave", () => light(selected));
  svg.addEventListener("keydown", (event) => {
    const box = event.target.closest(".node");
    if (box && (event.key === "Enter" || event.key === " ")) {
      event.preventDefault();
      select(box.dataset.node, false);
    }
  });
  document.addEventListener("keydown", (event) => {
    if (selected === null || event.target.matches("input, button")) return;
    const step = { ArrowRight: 1, ArrowLeft: -1 }[event.key];
    const next = order[order.indexOf(selected) + (step || 0)];
    if (step && next !== undefined) {
      event.preventDefault();
      select(next, true);
      boxOf.get(next).focus({ preventScroll: true });
    }
  });
  document.getElementById("steps").addEventListener("click", (event) => {
    const pick = event.target.closest(".pick");
    if (pick) select(pick.dataset.node, true);
  });

  let pending = false;
  timeline.addEventListener("scroll", () => {
    // reading where a scroll of ours went would lay the page out once more for nothing
    if (scrolled) {
      scrolled = false;
      return;
    }
    if (pending) return;
    pending = true;
    requestAnimationFrame(() => {
      pending = false;
      view.left = timeline.scrollLeft;
      draw();
      overview.paint();
    });
  });

  // the filter: an unchecked kind is hidden on the timeline and in the detail pane, where
  // "(hidden)" says how many of its links are left out
  for (const box of document.querySelectorAll("#filter input")) {
    const apply = () => document.body.classList.toggle("hide-" + box.value, !box.checked);
    box.addEventListener("change", () => { apply(); overview.paint(); });
    apply();
  }

  // ---- the summary: a long one is collapsed to its first sentences ----
  const summary = document.getElementById("summary");
  const more = summary.querySelector(".more");
  const moreText = more.textContent;
  more.addEventListener("click", () => {
    const rest = summary.querySelector(".rest");
    const open = rest.hidden;
    rest.hidden = !open;
    summary.querySelector(".ellipsis").hidden = open;
    summary.classList.toggle("collapsed", !open);
    more.setAttribute("aria-expanded", String(open));
    more.textContent = open ? "Show less" : moreText;
  });

  // ---- the search box: a step number (or init, goal), or words of its action ----
  const search = document.getElementById("search");
  const find = search.querySelector("input");
  const said = search.querySelector(".matches");
  const actions = boxes.map((box) => box.querySelector("title").textContent.toLowerCase());
  let matches = [];
  let current = -1;
  function look() {
    const query = find.value.trim().toLowerCase();
    matches = [];
    current = -1;
    if (query === "") {
      said.textContent = "";
    } else if (/^\d+$/.test(query) || query === "init" || query === "goal") {
      const node = String(Number.isNaN(Number(query)) ? query : Number(query));
      if (boxOf.has(node)) matches = [order.indexOf(node)];
      said.textContent = matches.length ? "" : "no such step";
    } else {
      const words = query.split(/\s+/);
      actions.forEach((action, i) => {
        if (words.every((word) => action.includes(word))) matches.push(i);
      });
      said.textContent = matches.length ? "" : "no step matches";
    }
    if (matches.length) step(1);
    else overview.paint();
  }
  function step(by) {
    if (!matches.length) return;
    current = (current + by + matches.length) % matches.length;
    if (matches.length > 1) said.textContent = `${current + 1} of ${matches.length}`;
    select(order[matches[current]], true);
  }
  find.addEventListener("input", look);
  find.addEventListener("keydown", (event) => {
    if (event.key === "Enter") {
      event.preventDefault();
      step(event.shiftKey ? -1 : 1);
    }
  });
  search.querySelector(".next").addEventListener("click", () => step(1));
  search.addEventListener("submit", (event) => event.preventDefault());

  // ---- the overview: the whole plan in one strip, zoomable, beside the timeline ----
  const overview = (() => {
    const strip = document.getElementById("overview");
    const canvas = strip.querySelector("canvas");
    let from = 0;
    let to = width;  // the part of the drawing's x axis the strip shows
    // links per box, by kind (in and out), for the strip's bars
    const per = boxes.map((box) => {
      const kinds = { E: 0, D: 0, C: 0 };
      for (const link of linksOf.get(box.dataset.node)) kinds[link.kind] += 1;
      return kinds;
    });
    // the bars' scale: the 95th percentile of the steps' counts, so that a few steps with
    // very many links do not flatten all the others (theirs are cut at the strip's edge)
    const heights = per.filter((_, i) => order[i] !== "init" && order[i] !== "goal")
      .map((kinds) => Math.max(kinds.E + kinds.C, kinds.D)).sort((a, b) => a - b);
    const most = Math.max(1, heights[Math.floor(heights.length * 0.95)] || 1);
    const superfluous = boxes.map((box) => box.classList.contains("superfluous"));
    const style = getComputedStyle(document.documentElement);
    const colours = Object.fromEntries(["--e", "--d", "--grey"].map(
      (name) => [name, style.getPropertyValue(name).trim()]));
    const colour = (name) => colours[name];
    const shown = () => !strip.hidden;
    function fit() {
      strip.hidden = !(width > view.span + 1);
      if (!shown()) return;
      canvas.width = Math.max(200, strip.clientWidth - 110);
    }
    const toStrip = (x) => (x - from) / (to - from) * canvas.width;
    const toDrawing = (px) => from + px / canvas.width * (to - from);
    function paint() {
      if (!shown()) return;
      const ink = canvas.getContext("2d");
      const h = canvas.height;
      const axis = Math.round(h / 2);
      ink.clearRect(0, 0, canvas.width, h);
      ink.fillStyle = "#fff";
      ink.fillRect(0, 0, canvas.width, h);
      const hidden = (kind) => document.body.classList.contains("hide-" + kind);
      const column = Math.max(1, Math.floor(canvas.width / Math.max(1, middle.length)));
      for (let i = 0; i < middle.length; i++) {
        const x = Math.floor(toStrip(middle[i]));
        if (x < -column || x > canvas.width) continue;
        const above = (hidden("E") ? 0 : per[i].E) + (hidden("C") ? 0 : per[i].C);
        const below = hidden("D") ? 0 : per[i].D;
        const room = axis - 4;
        ink.fillStyle = colour("--e");
        ink.fillRect(x, axis - 1 - Math.ceil(Math.min(above, most) / most * room), column,
          Math.ceil(Math.min(above, most) / most * room));
        ink.fillStyle = colour("--d");
        ink.fillRect(x, axis + 1, column, Math.ceil(Math.min(below, most) / most * room));
        if (superfluous[i]) {
          ink.fillStyle = colour("--grey");
          ink.fillRect(x, axis - 1, column, 2);
        }
      }
      ink.fillStyle = "#f0b400";  // the matches of a search
      for (const i of matches) ink.fillRect(Math.floor(toStrip(middle[i])) - 1, 0, 2, 4);
      if (selected !== null) {
        ink.fillStyle = "#000";
        ink.fillRect(Math.floor(toStrip(middle[order.indexOf(selected)])) - 1, 0, 2, h);
      }
      const left = toStrip(view.left);
      const right = toStrip(view.left + view.span);
      ink.strokeStyle = "#000";
      ink.lineWidth = 1.5;
      ink.strokeRect(left + 0.5, 0.75, Math.max(3, right - left - 1), h - 1.5);
      strip.dataset.from = String(Math.round(from));  // what the strip shows, for the tests
      strip.dataset.to = String(Math.round(to));
    }
    // zooming keeps `at` (a point of the drawing) where it is on the strip
    function zoom(factor, at) {
      const span = Math.min(width, Math.max(view.span, (to - from) * factor));
      const share = (at - from) / (to - from);
      from = Math.max(0, Math.min(width - span, at - share * span));
      to = from + span;
      paint();
    }
    function moveTo(px) {
      const at = toDrawing(px);
      scrollTo(at - view.span / 2);
      // the strip follows when the frame leaves it
      const span = to - from;
      if (at < from || at > to) {
        from = Math.max(0, Math.min(width - span, at - span / 2));
        to = from + span;
      }
      draw();
      paint();
    }
    let dragging = false;
    canvas.addEventListener("pointerdown", (event) => {
      dragging = true;
      canvas.setPointerCapture(event.pointerId);
      moveTo(event.offsetX);
    });
    canvas.addEventListener("pointermove", (event) => { if (dragging) moveTo(event.offsetX); });
    canvas.addEventListener("pointerup", () => { dragging = false; });
    canvas.addEventListener("wheel", (event) => {
      event.preventDefault();
      zoom(event.deltaY < 0 ? 0.5 : 2, toDrawing(event.offsetX));
    }, { passive: false });
    strip.querySelector(".zoom").addEventListener("click", (event) => {
      const button = event.target.closest("button");
      if (!button) return;
      const centre = view.left + view.span / 2;
      if (button.dataset.zoom === "in") zoom(0.5, centre);
      else if (button.dataset.zoom === "out") zoom(2, centre);
      else { from = 0; to = width; paint(); }
    });
    window.addEventListener("resize", () => {
      view.span = timeline.clientWidth || 1200;
      view.left = timeline.scrollLeft;
      fit();
      paint();
      draw();
    });
    fit();
    return { paint };
  })();
  draw();
  overview.paint();
  if (unplacedSections.length) placeLater();
  const asked = decodeURIComponent(location.hash.replace(/^#step-/, ""));
  if (boxOf.has(asked)) select(asked, true);
})();
