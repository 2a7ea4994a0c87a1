// foonkb's task-tree page: draws the views of <script id="foonkb-data"> (written by foonkb/view.py)
// with Cytoscape.js and the dagre layout, and wires the panel: a view selector, details, collapse,
// search, replay. Every text from the data is set with textContent, never as HTML.
(function () {
  "use strict";
  const bundle = JSON.parse(document.getElementById("foonkb-data").textContent);
  cytoscape.use(cytoscapeDagre);
  let data = null;      // the view shown
  let cy = null;        // its graph
  let entries = null;   // node id -> object or step of data
  let replayAt = null;  // the replay's step, null before the replay is used
  let hiddenBy = null;  // collapsed step id -> the nodes it hides
  let hideCount = null; // node id -> how many collapses hide it
  let showRaw = false;  // the kitchen's items drawn as nodes of their own (the button)

  // Labels wrapped at word boundaries; node boxes sized to them.
  const LINE = 18;
  const FONT_SIZE = 11;
  const MIN_FONT_SIZE = 5; // px on the screen: smaller labels are not drawn
  const READABLE = 10;     // px on the screen: a label this high reads; below, a click zooms in
  const ZOOM_TO = 12 / FONT_SIZE; // the zoom a click gives: labels 12 px high
  const WITH_LINE = 30;    // characters a line of what a step takes from the kitchen
  const WITH_LINES = 3;    // lines of it at most (all of it in the step's details)
  function wrap(text, width) {
    width = width || LINE;
    const lines = [];
    let line = "";
    text.split(/\s+/).forEach(function (word) {
      if (line && (line + " " + word).length > width) { lines.push(line); line = word; }
      else { line = line ? line + " " + word : word; }
    });
    if (line) { lines.push(line); }
    return lines;
  }
  function sized(lines) {
    const longest = Math.max.apply(null, lines.map(function (l) { return l.length; }));
    return { label: lines.join("\n"), w: Math.max(56, longest * 6.6 + 16), h: lines.length * 14 + 12 };
  }
  function rateText(rate) { return rate === null || rate === undefined ? "" : rate.toFixed(2); }
  function stepLines(s) {
    // A tree's steps by their place in execution; a neighbourhood's units by their unit id.
    const lines = wrap((data.replay ? s.number + ". " : "unit " + s.unit_id + ": ") + s.motion);
    const info = [rateText(s.success_rate), s.by === "human" ? "human" : ""].filter(Boolean).join(" · ");
    if (info) { lines.push(info); }
    // The kitchen's items and utensils it takes, folded into it (see folds below).
    const taken = s.inputs.filter(function (o) { return folded.has(o); }).map(function (o) { return entries.get(o).short; });
    if (taken.length) {
      const more = wrap("with " + taken.join(", "), WITH_LINE);
      if (more.length > WITH_LINES) { more.length = WITH_LINES; more[WITH_LINES - 1] += " …"; }
      lines.push.apply(lines, more);
    }
    return lines;
  }
  // Objects no step makes, from the kitchen, its utensils or the cook (raw items): each is folded
  // into the steps that use it (their labels list it) and drawn only on "Show the kitchen's items".
  let folded = new Set();
  function folds(o) {
    return !o.made_by.length && o.used_by.length > 0 && (o.kind === "kitchen" || o.kind === "utensil" || o.kind === "brought");
  }

  // Shelf packing: the tallest pieces first, rows about as wide as the pieces' area is square.
  function packInRows(parts) {
    const GAP = 40;
    const boxes = parts.map(function (part) { return { part: part, box: part.boundingBox() }; });
    boxes.sort(function (a, b) { return b.box.h - a.box.h; });
    const area = boxes.reduce(function (sum, b) { return sum + (b.box.w + GAP) * (b.box.h + GAP); }, 0);
    const width = Math.max(Math.sqrt(area) * 1.4, Math.max.apply(null, boxes.map(function (b) { return b.box.w; })));
    let x = 0, y = 0, rowHeight = 0;
    boxes.forEach(function (b) {
      if (x > 0 && x + b.box.w > width) { x = 0; y += rowHeight + GAP; rowHeight = 0; }
      b.part.nodes().shift({ x: x - b.box.x1, y: y - b.box.y1 });
      x += b.box.w + GAP;
      rowHeight = Math.max(rowHeight, b.box.h);
    });
  }

  function draw(index) {
    const started = performance.now();
    data = bundle.views[index];
    entries = new Map();
    data.objects.forEach(function (o) { entries.set(o.id, o); });
    data.steps.forEach(function (s) { entries.set(s.id, s); });
    replayAt = null;
    hiddenBy = new Map();
    hideCount = new Map();
    if (cy !== null) { cy.destroy(); }
    folded = new Set(data.objects.filter(folds).map(function (o) { return o.id; }));
    const elements = [];
    // Set aside from the layout (see below): utensils, and the kitchen's items folded into their steps.
    const aside = new Set();
    data.objects.forEach(function (o) {
      if (o.kind === "utensil") { aside.add(o.id); }
      const size = sized(wrap(o.short));
      elements.push({ group: "nodes", data: { id: o.id, node: "object", kind: o.kind, label: size.label, w: size.w, h: size.h,
        aside: aside.has(o.id) || folded.has(o.id) }, classes: folded.has(o.id) && !showRaw ? "folded" : "" });
    });
    data.steps.forEach(function (s) {
      const size = sized(stepLines(s));
      elements.push({ group: "nodes", data: { id: s.id, node: "step", actor: s.by || "robot", change: s.change || "",
        label: size.label, w: size.w, h: size.h } });
    });
    data.edges.forEach(function (e, i) {
      elements.push({ group: "edges", data: { id: "e" + i, source: e.source, target: e.target, utensil: e.utensil,
        aside: aside.has(e.source) || aside.has(e.target) || folded.has(e.source) },
        classes: folded.has(e.source) && !showRaw ? "folded" : "" });
    });

    const big = elements.length > 600;
    cy = cytoscape({
      container: document.getElementById("graph"),
      elements: elements,
      layout: { name: "preset" },
      textureOnViewport: big,
      hideEdgesOnViewport: big,
      minZoom: 0.05,
      maxZoom: 4,
      style: [
        { selector: "node", style: { "text-wrap": "wrap", "text-valign": "center", "text-halign": "center",
          "font-size": FONT_SIZE, "width": "data(w)", "height": "data(h)", "border-width": 1, "border-color": "#555",
          "min-zoomed-font-size": MIN_FONT_SIZE, "background-color": "#ffffff" } },
        { selector: 'node[node = "object"]', style: { "shape": "round-rectangle" } },
        { selector: 'node[kind = "goal"], node[kind = "focus"]', style: { "background-color": "#ffd54f", "border-width": 4,
          "border-style": "double", "border-color": "#8d6e00", "font-weight": "bold" } },
        { selector: 'node[kind = "kitchen"]', style: { "background-color": "#c6e5b1" } },
        { selector: 'node[kind = "utensil"]', style: { "background-color": "#e0e0e0", "shape": "rectangle" } },
        { selector: 'node[kind = "brought"]', style: { "background-color": "#d1c4e9" } },
        { selector: 'node[kind = "lacking"]', style: { "background-color": "#ffcdd2", "border-width": 2, "border-style": "dashed",
          "border-color": "#c62828" } },
        { selector: 'node[node = "step"]', style: { "shape": "rectangle", "background-color": "#f4b6b6", "font-weight": "bold" } },
        { selector: 'node[actor = "human"]', style: { "background-color": "#9ecae1" } },
        { selector: 'node[change = "adapted"]', style: { "border-width": 3, "border-color": "#7b1fa2" } },
        { selector: 'node[change = "added"]', style: { "border-width": 3, "border-style": "dashed", "border-color": "#ef6c00" } },
        { selector: "edge", style: { "curve-style": "straight", "target-arrow-shape": "triangle", "width": 1.2, "line-color": "#888",
          "target-arrow-color": "#888", "arrow-scale": 0.8 } },
        { selector: "edge[?utensil]", style: { "line-style": "dashed", "line-color": "#c8c8c8", "target-arrow-color": "#c8c8c8" } },
        { selector: "node:selected", style: { "overlay-color": "#1565c0", "overlay-opacity": 0.25, "overlay-padding": 5 } },
        { selector: ".folded", style: { "display": "none" } },
        { selector: ".uses-match", style: { "border-width": 4, "border-color": "#1565c0", "border-style": "dotted", "opacity": 1 } },
        { selector: ".collapsed", style: { "border-width": 4, "border-style": "double", "border-color": "#000000" } },
        { selector: ".faded", style: { "opacity": 0.2 } },
        { selector: ".match", style: { "border-width": 4, "border-color": "#1565c0", "opacity": 1 } },
        { selector: ".unavailable", style: { "opacity": 0.3 } },
        { selector: ".available", style: { "border-width": 3, "border-color": "#2e7d32", "opacity": 1 } },
        { selector: ".done", style: { "opacity": 0.6 } },
        { selector: ".next", style: { "border-width": 4, "border-color": "#ef6c00", "opacity": 1 } },
        { selector: ".blocked", style: { "border-width": 4, "border-color": "#c62828", "opacity": 1 } }
      ]
    });

    const created = performance.now();
    // Layers by dagre's network-simplex ranker (it keeps edges short: an output no step uses, a
    // bowl left empty, sits just under the step that makes it, not down at the goal), without the
    // nodes that would pull the picture out of shape: a utensil used by ten steps sits beside the
    // first, its other uses drawn dashed, and so does a folded item (drawn on "Show the kitchen's
    // items").
    const DAGRE = { name: "dagre", rankDir: "TB", ranker: "network-simplex", nodeSep: 16, rankSep: 34, edgeSep: 6, animate: false, fit: false };
    const parts = cy.elements("[!aside]").components();
    if (parts.length === 1) {
      parts[0].layout(DAGRE).run();
    } else {
      // Separate pieces (a neighbourhood's units that share nothing but the object asked about's
      // makers) are laid out each on its own and packed in rows, not strung out in one line.
      parts.forEach(function (part) { part.layout(DAGRE).run(); });
      packInRows(parts);
    }
    const laidOut = performance.now();
    // A node set aside goes beside its step, in the first free place: down the step's side, then
    // a column further out; never over a node laid out or placed before it. Those drawn at first
    // (utensils a step makes) are placed before the folded items, so they sit nearest.
    const GAP = 6;
    const taken = cy.nodes("[!aside]").map(function (n) { return n.boundingBox({ includeLabels: false }); });
    function free(box) {
      return taken.every(function (o) { return box.x2 + GAP <= o.x1 || o.x2 + GAP <= box.x1 || box.y2 + GAP <= o.y1 || o.y2 + GAP <= box.y1; });
    }
    function besideOf(node, stepNumber, side) {
      const step = cy.getElementById("s" + stepNumber);
      const p = step.position();
      const w = node.width() / 2, h = node.height() / 2;
      let at = null;
      for (let column = 0; column < 12 && at === null; column++) {
        const x = p.x + side * (step.width() / 2 + w + 14 + column * (2 * w + 14));
        for (let row = 0; row < 12; row++) {
          const y = p.y - step.height() / 2 + h + row * (2 * h + GAP);
          if (free({ x1: x - w, x2: x + w, y1: y - h, y2: y + h })) { at = { x: x, y: y }; break; }
        }
      }
      // Nowhere free near the step (a crowded layer): the first place, as before.
      if (at === null) { at = { x: p.x + side * (step.width() / 2 + w + 14), y: p.y - step.height() / 2 + h }; }
      node.position(at);
      taken.push({ x1: at.x - w, x2: at.x + w, y1: at.y - h, y2: at.y + h });
    }
    folded.forEach(function (id) { aside.add(id); });
    [...aside].sort(function (a, b) { return folded.has(a) - folded.has(b); }).forEach(function (id) {
      const o = entries.get(id);
      const node = cy.getElementById(id);
      if (o.used_by.length) { besideOf(node, Math.min.apply(null, o.used_by), -1); }
      else if (o.made_by.length) { besideOf(node, Math.min.apply(null, o.made_by), 1); }
    });
    startView();
    // Labels are drawn from the zoom at which their text is readable (the style's
    // min-zoomed-font-size): a 100-unit tree fitted to the window starts without them, and
    // measuring 300 labels it would not draw is a third of its loading time.
    let labelled = false;
    function labels() {
      if (!labelled && cy.zoom() * FONT_SIZE >= MIN_FONT_SIZE) {
        labelled = true;
        cy.style().selector("node").style({ "label": "data(label)" }).update();
        cy.off("zoom", labels);
      }
    }
    labels();
    if (!labelled) { cy.on("zoom", labels); }
    cy.on("mouseover", "node", hover);
    cy.on("mouseout", "node", function () { tooltip.hidden = true; });
    // Fitted too small to read, a click zooms in where it is (labels 12 px high): every step is
    // one click from readable; a click on a node brings it into the window, readable, and selects it.
    cy.on("tap", function (event) {
      const onNode = event.target !== cy && event.target.isNode();
      if (onNode) { goTo(event.target.id()); }
      else if (cy.zoom() * FONT_SIZE < READABLE) { cy.zoom({ level: ZOOM_TO, renderedPosition: event.renderedPosition }); }
    });
    cy.on("dbltap", 'node[node = "step"]', function (event) { toggleCollapse(event.target); showDetails(event.target.id()); });
    showPanel();
    const placed = performance.now();
    const shown = { cy: cy, data: data, view: index, replayTo: replayTo, select: select, show: show, goTo: goTo, readable: READABLE,
      fontSize: FONT_SIZE, zoomTo: ZOOM_TO, folded: [...folded],
      toggleCollapse: function (id) { toggleCollapse(cy.getElementById(id)); }, ready: false };
    window.foonkbView = shown;
    // Ready once the first frame is drawn on the canvas.
    cy.one("render", function () {
      const now = performance.now();
      shown.timings = { create: created - started, layout: laidOut - created, place: placed - laidOut, render: now - placed };
      shown.loadMs = now - started;
      shown.sinceNavigation = now;
      shown.ready = true;
    });
  }
  function fitShown() { cy.fit(cy.elements(":visible"), 24); }
  // The first view: the whole tree where its labels read fitted to the window; else labels 12 px
  // high, step 1 (where the replay starts) in the window's upper middle; a neighbourhood (no
  // replay: foonkb view), the object asked about in the middle.
  function startView() {
    fitShown();
    if (cy.zoom() * FONT_SIZE >= READABLE) { return; }
    cy.zoom(ZOOM_TO);
    const z = cy.zoom();
    const box = cy.elements(":visible").boundingBox();
    const first = data.replay ? cy.getElementById("s1") : cy.nodes('[kind = "focus"]');
    const at = first.length ? first.position() : { x: box.x1, y: box.y1 };
    const share = data.replay ? 4 : 2; // of the window's height above it
    function within(low, high, wanted) { return Math.min(low, Math.max(high, wanted)); }
    cy.pan({ x: within(24 - box.x1 * z, cy.width() - 24 - box.x2 * z, cy.width() / 2 - at.x * z),
      y: within(24 - box.y1 * z, cy.height() - 24 - box.y2 * z, cy.height() / share - at.y * z) });
  }
  // A step (or object) in the middle of the window, its label readable, and its details shown.
  function goTo(id) {
    const node = cy.getElementById(id);
    if (cy.zoom() * FONT_SIZE < READABLE) { cy.zoom(ZOOM_TO); cy.center(node); }
    else {
      const b = node.renderedBoundingBox({ includeLabels: false });
      if (b.x1 < 0 || b.y1 < 0 || b.x2 > cy.width() || b.y2 > cy.height()) { cy.center(node); }
    }
    select(id);
  }
  document.getElementById("fit").addEventListener("click", fitShown);
  const rawButton = document.getElementById("raw");
  rawButton.addEventListener("click", function () {
    showRaw = !showRaw;
    rawButton.textContent = showRaw ? "Fold the kitchen's items into their steps" : "Show the kitchen's items";
    cy.elements().filter(function (e) { return folded.has(e.isNode() ? e.id() : e.source().id()); })
      .forEach(function (e) { if (showRaw) { e.removeClass("folded"); } else { e.addClass("folded"); } });
  });

  // ---- the panel of a view: summary, legend, cleared search, replay and details ----
  function showPanel() {
    const summary = document.getElementById("summary");
    summary.replaceChildren();
    // A long account (an adapted recipe's ingredients) folds after its first lines.
    const SHOWN = 1;
    data.summary.slice(0, SHOWN).forEach(function (line) { const p = element("p", line); p.title = line; summary.appendChild(p); });
    if (data.summary.length > SHOWN) {
      const more = element("details");
      more.appendChild(element("summary", (data.summary.length - SHOWN) + " more lines"));
      data.summary.slice(SHOWN).forEach(function (line) { more.appendChild(element("p", line)); });
      summary.appendChild(more);
    }
    // The kinds this view uses, as foonkb/view.py's legend_rows found them (the drawing's legend too).
    const used = new Set(data.legend.map(function (k) { return (k[1] ? "step-" : "object-") + k[0]; }));
    const legend = document.getElementById("legend-list");
    legend.replaceChildren();
    bundle.kinds.forEach(function (k) {
      if (!used.has(k.css)) { return; }
      const item = element("li");
      item.appendChild(element("span", undefined, "swatch " + k.css));
      item.appendChild(document.createTextNode(k.text));
      item.dataset.kind = k.kind;
      legend.appendChild(item);
    });
    searchBox.value = "";
    searchStatus.textContent = "";
    document.getElementById("replay").hidden = !data.replay;
    const slider = document.getElementById("replay-slider");
    slider.max = String(data.steps.length);
    slider.value = "0";
    const status = document.getElementById("replay-status");
    status.textContent = "Step through the tree with the buttons or the slider.";
    delete status.dataset.goalAvailable;
    delete status.dataset.step;
    showSteps();
  }
  // Details before a click: every step, each a link that brings it into the window, readable.
  function showSteps() {
    details.replaceChildren(element("p", "Click a step or an object, or a step here to go to it.", "hint"));
    const list = element("ol");
    list.id = "step-list";
    data.steps.forEach(function (s) {
      const item = element("li");
      item.value = data.replay ? s.number : s.unit_id;
      const made = s.outputs.filter(function (o) { return entries.get(o).kind !== "utensil"; }).map(function (o) { return entries.get(o).short; });
      const link = element("a", s.motion + (made.length ? ": " + made[0] : ""));
      link.href = "#";
      link.dataset.step = s.id;
      link.addEventListener("click", function (e) { e.preventDefault(); goTo(s.id); });
      item.appendChild(link);
      list.appendChild(item);
    });
    details.appendChild(list);
  }

  // ---- hover: the whole object ----
  const tooltip = document.getElementById("tooltip");
  function hover(event) {
    const entry = entries.get(event.target.id());
    tooltip.textContent = entry.node === "object" ? entry.text : entry.number + ". " + entry.motion + (entry.unit_id !== null ? " (unit " + entry.unit_id + ")" : "");
    const where = event.originalEvent || { clientX: 0, clientY: 0 };
    tooltip.style.left = (where.clientX + 14) + "px";
    tooltip.style.top = (where.clientY + 14) + "px";
    tooltip.hidden = false;
  }

  // ---- details of a clicked node ----
  const details = document.getElementById("details-body");
  function element(tag, text, className) {
    const e = document.createElement(tag);
    if (text !== undefined) { e.textContent = text; }
    if (className) { e.className = className; }
    return e;
  }
  function objectList(title, ids) {
    const box = element("div");
    box.appendChild(element("h3", title + " (" + ids.length + ")"));
    const list = element("ul");
    list.className = title.toLowerCase();
    ids.forEach(function (id) {
      const item = element("li");
      const link = element("a", entries.get(id).text);
      link.href = "#";
      link.addEventListener("click", function (e) { e.preventDefault(); select(id); });
      item.appendChild(link);
      list.appendChild(item);
    });
    box.appendChild(list);
    return box;
  }
  function stepNumbers(numbers) { return numbers.length ? numbers.join(", ") : "none"; }
  function showDetails(id) {
    const entry = entries.get(id);
    details.replaceChildren();
    const back = element("a", "All the steps");
    back.href = "#";
    back.className = "back";
    back.addEventListener("click", function (e) { e.preventDefault(); cy.elements().unselect(); showSteps(); });
    if (entry.node === "step") {
      details.appendChild(element("p", (data.replay ? "Step " + entry.number : "Unit " + entry.unit_id) + ": " + entry.motion, "title"));
      if (entry.unit_id !== null) { details.appendChild(element("p", "FOON unit " + entry.unit_id + ", depth " + entry.depth)); }
      if (entry.success_rate !== null) { details.appendChild(element("p", "success rate " + rateText(entry.success_rate))); }
      if (entry.by) { details.appendChild(element("p", "done by the " + entry.by)); }
      if (entry.change && entry.change !== "unchanged") { details.appendChild(element("p", entry.change + " step")); }
      entry.changes.forEach(function (c) { details.appendChild(element("p", c, "hint")); });
      details.appendChild(objectList("Inputs", entry.inputs));
      details.appendChild(objectList("Outputs", entry.outputs));
      const node = cy.getElementById(id);
      const button = element("button", node.hasClass("collapsed") ? "Expand what feeds it" : "Collapse what feeds it");
      button.id = "collapse";
      button.addEventListener("click", function () { toggleCollapse(node); showDetails(id); });
      details.appendChild(button);
    } else {
      details.appendChild(element("p", entry.text, "title"));
      const kind = bundle.kinds.find(function (k) { return !k.step && k.kind === entry.kind; });
      details.appendChild(element("p", "kind: " + (kind ? kind.text : entry.kind)));
      details.appendChild(element("p", "label: " + entry.label));
      details.appendChild(element("p", "states: " + (entry.states.length ? entry.states.join(", ") : "none")));
      details.appendChild(element("p", "ingredients: " + (entry.ingredients.length ? entry.ingredients.join(", ") : "none")));
      details.appendChild(element("p", "container: " + (entry.container || "none")));
      details.appendChild(element("p", "made by step " + stepNumbers(entry.made_by)));
      details.appendChild(element("p", "used by step " + stepNumbers(entry.used_by)));
    }
    details.appendChild(element("p")).appendChild(back);
  }
  function select(id) {
    cy.elements().unselect();
    const node = cy.getElementById(id);
    node.select();
    showDetails(id);
  }

  // ---- collapse and expand what feeds a step ----
  // Hidden: the steps of its sub-tree (steps it depends on) none of whose outputs another step
  // outside the sub-tree uses, and the objects only hidden steps and this one touch (its own
  // outputs stay). A node hidden by two collapses comes back when both are expanded.
  function touching(map, id) { return map.get(id) || []; }
  function toggleCollapse(step) {
    const id = step.id();
    if (hiddenBy.has(id)) {
      hiddenBy.get(id).forEach(function (n) {
        const left = hideCount.get(n.id()) - 1;
        hideCount.set(n.id(), left);
        if (left === 0) { n.removeStyle("display"); }
      });
      hiddenBy.delete(id);
      step.removeClass("collapsed");
      return;
    }
    const producers = new Map();
    const consumers = new Map();
    data.steps.forEach(function (s) {
      s.inputs.forEach(function (o) { consumers.set(o, touching(consumers, o).concat([s.id])); });
      s.outputs.forEach(function (o) { producers.set(o, touching(producers, o).concat([s.id])); });
    });
    const inside = new Set(step.predecessors('node[node = "step"]').map(function (n) { return n.id(); }));
    const keep = new Set();
    const queue = [];
    function feeds(s) {
      s.inputs.forEach(function (o) {
        touching(producers, o).forEach(function (p) { if (inside.has(p) && !keep.has(p)) { keep.add(p); queue.push(p); } });
      });
    }
    data.steps.forEach(function (s) { if (!inside.has(s.id) && s.id !== id) { feeds(s); } });
    while (queue.length) { feeds(entries.get(queue.pop())); }
    const gone = new Set([...inside].filter(function (s) { return !keep.has(s); }));
    const own = new Set(entries.get(id).outputs);
    const hiddenIds = [...gone];
    data.objects.forEach(function (o) {
      const around = touching(producers, o.id).concat(touching(consumers, o.id));
      if (!own.has(o.id) && around.length && around.every(function (s) { return gone.has(s) || s === id; })) { hiddenIds.push(o.id); }
    });
    if (hiddenIds.length === 0) { return; }
    const hidden = cy.collection(hiddenIds.map(function (h) { return cy.getElementById(h); }));
    hidden.forEach(function (n) {
      hideCount.set(n.id(), (hideCount.get(n.id()) || 0) + 1);
      n.style("display", "none");
    });
    hiddenBy.set(id, hidden);
    step.addClass("collapsed");
  }

  // ---- search ----
  const searchBox = document.getElementById("search-box");
  const searchStatus = document.getElementById("search-status");
  function search() {
    const query = searchBox.value.trim().toLowerCase();
    cy.nodes().removeClass("match faded uses-match");
    if (!query) { searchStatus.textContent = ""; return cy.collection(); }
    const matches = cy.nodes('[node = "object"]').filter(function (n) { return entries.get(n.id()).text.toLowerCase().includes(query); });
    cy.nodes().not(matches).addClass("faded");
    matches.addClass("match");
    // A match folded into its steps: the steps are marked.
    matches.filter(function (n) { return n.hasClass("folded"); }).forEach(function (n) {
      entries.get(n.id()).used_by.forEach(function (k) { cy.getElementById("s" + k).removeClass("faded").addClass("uses-match"); });
    });
    searchStatus.textContent = matches.length === 1 ? "1 object matches" : matches.length + " objects match";
    return matches;
  }
  searchBox.addEventListener("input", search);
  searchBox.addEventListener("keydown", function (e) {
    if (e.key === "Enter") { search(); const m = cy.nodes(".match:visible, .uses-match"); if (m.length) { cy.fit(m, 80); } }
  });

  // ---- replay: what is available after each step ----
  // Each step needs data.steps[i].needs and makes .makes, the sets foonkb.validate.replay uses.
  function replayState(k) {
    const available = new Set(data.start);
    let blocked = null;
    for (let i = 0; i < k; i++) {
      const s = data.steps[i];
      const lacking = s.needs.filter(function (id) { return !available.has(id); });
      if (lacking.length) { blocked = { step: s, lacking: lacking }; break; }
      s.makes.forEach(function (id) { available.add(id); });
    }
    return { available: available, blocked: blocked };
  }
  function replayTo(k) {
    const total = data.steps.length;
    k = Math.max(0, Math.min(total, k));
    replayAt = k;
    const state = replayState(k);
    const reached = state.blocked ? state.blocked.step.number - 1 : k;
    cy.nodes().removeClass("available unavailable done next blocked");
    cy.nodes('[node = "object"]').forEach(function (n) { n.addClass(state.available.has(n.id()) ? "available" : "unavailable"); });
    data.steps.forEach(function (s) {
      const node = cy.getElementById(s.id);
      if (s.number <= reached) { node.addClass("done"); }
      else if (state.blocked && s.number === state.blocked.step.number) { node.addClass("blocked"); }
      else if (s.number === reached + 1) { node.addClass("next"); }
    });
    const slider = document.getElementById("replay-slider");
    slider.value = String(k);
    const status = document.getElementById("replay-status");
    const goalThere = data.goal !== null && state.available.has(data.goal);
    if (state.blocked) {
      status.textContent = "Step " + state.blocked.step.number + " (" + state.blocked.step.motion + ") cannot run: it needs " +
        state.blocked.lacking.map(function (id) { return entries.get(id).text; }).join("; ") + ", which no earlier step makes.";
    } else if (k === 0) {
      status.textContent = "Before the first step: " + state.available.size + " objects of the kitchen available.";
    } else {
      const s = data.steps[k - 1];
      status.textContent = "After step " + k + " of " + total + " (" + s.motion + "): " + state.available.size +
        " objects available" + (goalThere ? "; the goal is available." : ".");
    }
    status.dataset.goalAvailable = goalThere ? "yes" : "no";
    status.dataset.step = String(k);
  }
  const slider = document.getElementById("replay-slider");
  slider.addEventListener("input", function () { replayTo(Number(slider.value)); });
  document.getElementById("replay-start").addEventListener("click", function () { replayTo(0); });
  document.getElementById("replay-back").addEventListener("click", function () { replayTo((replayAt === null ? 1 : replayAt) - 1); });
  document.getElementById("replay-next").addEventListener("click", function () { replayTo((replayAt === null ? 0 : replayAt) + 1); });
  document.getElementById("replay-end").addEventListener("click", function () { replayTo(data.steps.length); });

  // ---- which view: the selector, or the address's #name ----
  const choose = document.getElementById("view-select");
  function show(index) {
    choose.value = String(index);
    draw(index);
  }
  choose.addEventListener("change", function () {
    const index = Number(choose.value);
    history.replaceState(null, "", "#" + encodeURIComponent(bundle.views[index].name));
    draw(index);
  });
  function fromAddress() {
    const name = decodeURIComponent(location.hash.slice(1));
    const index = bundle.views.findIndex(function (v) { return v.name === name; });
    return index < 0 ? 0 : index;
  }
  window.addEventListener("hashchange", function () { show(fromAddress()); });
  // For tests and scripts, window.foonkbView: the graph, the view's data, how long drawing took
  // (loadMs, and its parts) and when it was drawn (sinceNavigation: ms since navigation started).
  show(fromAddress());
})();
