// The report's script (inlined into the page by report.py): pick a step, see its links.
// Every link of the timeline is <g class="link K" data-from="P" data-to="C">, every box
// <g class="node" data-node="N">; a step's paragraph is <section id="step-N">.
"use strict";
(() => {
  const svg = document.querySelector("#timeline svg");
  const detail = document.getElementById("detail");
  const boxes = Array.from(svg.querySelectorAll(".node"));
  const order = boxes.map((box) => box.dataset.node);
  const boxOf = new Map(boxes.map((box) => [box.dataset.node, box]));
  const linksOf = new Map(order.map((node) => [node, []]));
  for (const link of svg.querySelectorAll(".link")) {
    linksOf.get(link.dataset.from).push(link);
    linksOf.get(link.dataset.to).push(link);
  }

  let selected = null;
  let litNode = null;
  let lit = [];

  // highlight the links of `node` (null: none) and dim the others; a long plan repaints
  // thousands of links, so nothing is done when `node` is already lit
  function light(node) {
    if (node === litNode) return;
    litNode = node;
    for (const link of lit) link.classList.remove("hl");
    lit = node === null ? [] : linksOf.get(node);
    for (const link of lit) link.classList.add("hl");
    svg.classList.toggle("focus", node !== null);
  }

  function linkList(title, links) {
    const heading = document.createElement("h4");
    heading.textContent = title;
    const list = document.createElement("ul");
    list.className = "detail-links";
    for (const link of links) {
      const item = document.createElement("li");
      item.className = link.dataset.kind;
      item.textContent = link.querySelector("title").textContent;
      list.append(item);
    }
    return links.length ? [heading, list] : [];
  }

  // the detail pane: the step's paragraph, then its links in and out
  function describe(node) {
    const heading = document.createElement("h2");
    heading.textContent = boxOf.get(node).querySelector("title").textContent;
    const parts = [heading];
    const section = document.getElementById("step-" + node);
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
    parts.push(...linkList("Links in", links.filter((link) => link.dataset.to === node)));
    parts.push(...linkList("Links out", links.filter((link) => link.dataset.from === node)));
    detail.replaceChildren(...parts);
  }

  function select(node, reveal) {
    if (selected !== null) {
      boxOf.get(selected).classList.remove("selected");
      document.getElementById("step-" + selected)?.classList.remove("selected");
    }
    selected = node;
    const box = boxOf.get(node);
    box.classList.add("selected");
    document.getElementById("step-" + node)?.classList.add("selected");
    light(node);
    describe(node);
    if (reveal) box.scrollIntoView({ block: "nearest", inline: "center" });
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

  // the filter: an unchecked kind is hidden on the timeline and in the detail pane
  for (const box of document.querySelectorAll("#filter input")) {
    const apply = () => document.body.classList.toggle("hide-" + box.value, !box.checked);
    box.addEventListener("change", apply);
    apply();
  }

  const asked = decodeURIComponent(location.hash.replace(/^#step-/, ""));
  if (boxOf.has(asked)) select(asked, true);
})();
