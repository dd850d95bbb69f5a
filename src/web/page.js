// page.js — the page around the lab (docs/web.md): the address turned into
// the window's command line, the canvas's size, files picked or dropped
// into the in-memory folder /uploads, downloads, fullscreen, the link, the
// toolbar, and window.gimbal, which the browser tests drive. Everything the
// lab does is in the C++ (src/web/web_page.cpp); this file only carries.
'use strict';

(function () {
  const canvas = document.getElementById('canvas');
  const stage = document.getElementById('stage');
  const status = document.getElementById('status');
  const picker = document.getElementById('picker');
  const uploads = '/uploads';
  const linkFile = 'link.json';  // kLinkSceneFile in web_page.h
  const openable = /\.(json|glb|gltf)$/i;

  function say(text) {
    status.textContent = text;
    status.title = text;
  }

  // --- the address: ?key=value → --key value; #scene= → link.json
  const params = new URLSearchParams(location.search);
  let fixedSize = null;
  const args = [];
  for (const [key, value] of params) {
    if (key === 'size') {
      const m = /^(\d{2,5})x(\d{2,5})$/.exec(value);
      if (m) fixedSize = [Number(m[1]), Number(m[2])];
      else say('?size=' + value + ' is not WIDTHxHEIGHT; the canvas fills the window');
      continue;
    }
    args.push('--' + key);
    if (value !== '') args.push(value);
  }

  function base64UrlToText(code) {
    let b64 = code.replace(/-/g, '+').replace(/_/g, '/');
    while (b64.length % 4) b64 += '=';
    const binary = atob(b64);
    const bytes = Uint8Array.from(binary, (c) => c.charCodeAt(0));
    return new TextDecoder('utf-8', { fatal: true }).decode(bytes);
  }

  function textToBase64Url(text) {
    const bytes = new TextEncoder().encode(text);
    let binary = '';
    for (let i = 0; i < bytes.length; i += 0x8000) binary += String.fromCharCode.apply(null, bytes.subarray(i, i + 0x8000));
    return btoa(binary).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
  }

  let linkedScene = null;
  const hash = new URLSearchParams(location.hash.slice(1));
  if (hash.has('scene')) {
    try {
      linkedScene = base64UrlToText(hash.get('scene'));
      args.unshift(linkFile);
    } catch (e) {
      // The lab shows the reason, as for any broken file: a file it cannot parse.
      linkedScene = '(the link\'s #scene= is not base64url-encoded UTF-8)';
      args.unshift(linkFile);
    }
  }
  window.addEventListener('hashchange', () => location.reload());

  // --- the canvas: its pixels are CSS pixels × devicePixelRatio, or ?size
  function fitCanvas() {
    if (fixedSize) {
      stage.classList.add('fixed');
      stage.style.width = fixedSize[0] + 'px';
      stage.style.height = fixedSize[1] + 'px';
      if (canvas.width !== fixedSize[0]) canvas.width = fixedSize[0];
      if (canvas.height !== fixedSize[1]) canvas.height = fixedSize[1];
      return;
    }
    const ratio = window.devicePixelRatio || 1;
    const box = stage.getBoundingClientRect();
    const w = Math.max(1, Math.round(box.width * ratio));
    const h = Math.max(1, Math.round(box.height * ratio));
    if (canvas.width !== w) canvas.width = w;
    if (canvas.height !== h) canvas.height = h;
  }
  new ResizeObserver(fitCanvas).observe(stage);
  fitCanvas();

  // --- the lab's calls (web_page.cpp's EM_JS functions)
  const downloads = [];
  function download(blob, name) {
    const a = document.createElement('a');
    a.href = URL.createObjectURL(blob);
    a.download = name;
    document.body.appendChild(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(a.href), 60000);
    downloads.push({ name: name, size: blob.size, type: blob.type, blob: blob });
  }

  window.gimbalPage = {
    downloadCanvas(name) {
      // Called right after the frame is drawn: the drawing buffer still holds it.
      canvas.toBlob((blob) => {
        if (blob) download(blob, name);
        else say('the screenshot could not be encoded');
      }, 'image/png');
    },
    downloadFile(path, name) {
      download(new Blob([Module.FS.readFile(path)], { type: 'application/json' }), name);
    },
    pickFiles() {
      picker.value = '';
      picker.click();
    },
    fatal(text) {
      const box = document.createElement('pre');
      box.id = 'fatal';
      box.textContent = 'Gimbal Lab cannot run here: ' + text;
      box.style.cssText = 'margin: 24px; white-space: pre-wrap; color: #ff8a80; font-size: 18px;';
      stage.replaceChildren(box);
      say(text);
    },
    fullscreen(mode) {
      if (document.fullscreenElement) {
        document.exitFullscreen();
      } else if (mode === 0) {
        stage.requestFullscreen().catch(() => say('the browser refused fullscreen: press F11 or the button'));
        canvas.focus();
      }
    },
  };

  function call(name, ...values) {
    const types = values.map((v) => (typeof v === 'string' ? 'string' : 'number'));
    return Module.ccall(name, name === 'gimbal_state' || name === 'gimbal_link_scene' ? 'string' : 'number',
                        types, values);
  }

  // Files into /uploads, then the openable ones opened by name (a .gltf
  // finds its .bin and images beside it, as on a disk).
  async function openFiles(files) {
    const names = [];
    for (const file of files) {
      const name = file.name.replace(/[\/\n\r]/g, '_');
      const bytes = new Uint8Array(await file.arrayBuffer());
      Module.FS.writeFile(uploads + '/' + name, bytes);
      if (openable.test(name)) names.push(name);
    }
    if (names.length === 0) {
      say('nothing to open: pick a scene (.json) or a model (.glb, .gltf)');
      return;
    }
    call('gimbal_open_uploads', names.join('\n'));
  }
  picker.addEventListener('change', () => openFiles(Array.from(picker.files)));

  const dropShade = document.getElementById('drop');
  document.addEventListener('dragover', (e) => {
    e.preventDefault();
    dropShade.classList.add('shown');
  });
  document.addEventListener('dragleave', (e) => {
    if (e.relatedTarget === null) dropShade.classList.remove('shown');
  });
  document.addEventListener('drop', (e) => {
    e.preventDefault();
    dropShade.classList.remove('shown');
    if (e.dataTransfer && e.dataTransfer.files.length) openFiles(Array.from(e.dataTransfer.files));
  });

  // The keys the lab uses that a browser would take for itself.
  window.addEventListener('keydown', (e) => {
    const ctrl = e.ctrlKey || e.metaKey;
    if (e.key === 'F11' || e.key === 'F12' || e.key === 'F1' ||
        (ctrl && ['s', 'o', '=', '+', '-', '0'].includes(e.key.toLowerCase()))) {
      e.preventDefault();
    }
  }, true);

  function link() {
    const state = JSON.parse(call('gimbal_link_scene'));
    const query = new URLSearchParams(location.search);
    query.delete('tour');
    if (state.tour > 0) query.set('tour', String(state.tour));
    const text = JSON.stringify(JSON.parse(state.scene));
    const search = query.toString();
    return { url: location.origin + location.pathname + (search ? '?' + search : '') + '#scene=' + textToBase64Url(text),
             withoutModel: state.withoutModel };
  }

  const buttons = {
    open: () => call('gimbal_open'),
    save: () => call('gimbal_save'),
    screenshot: () => call('gimbal_screenshot'),
    fullscreen: () => call('gimbal_toggle_fullscreen'),
    smaller: () => call('gimbal_scale_ui', 1 / 1.125),
    larger: () => call('gimbal_scale_ui', 1.125),
    link: () => {
      const made = link();
      history.replaceState(null, '', made.url);
      const note = made.withoutModel ? ' (with the sword: a model from a file is not in links)' : '';
      if (navigator.clipboard) {
        navigator.clipboard.writeText(made.url).then(() => say('Link copied' + note),
                                                     () => say('Link in the address bar' + note));
      } else {
        say('Link in the address bar' + note);
      }
    },
    'about-button': () => document.getElementById('about').classList.toggle('open'),
  };
  for (const [id, action] of Object.entries(buttons)) {
    document.getElementById(id).addEventListener('click', () => {
      action();
      canvas.focus();  // the keys go on to the lab
    });
  }

  // --- what the tests (tests/web) drive
  window.gimbal = {
    ready: false,
    get frames() { return call('gimbal_frames'); },
    busy: () => call('gimbal_busy') !== 0,
    state: () => JSON.parse(call('gimbal_state')),
    openText: (name, text) => {
      Module.FS.writeFile(uploads + '/' + name, text);
      call('gimbal_open_uploads', name);
    },
    openBytes: (name, bytes) => {
      Module.FS.writeFile(uploads + '/' + name, bytes);
      call('gimbal_open_uploads', name);
    },
    tourStep: (n) => call('gimbal_tour_step', n),
    // The page as a new visit finds it, without loading it again.
    restart: () => call('gimbal_restart'),
    dismissMessage: () => call('gimbal_dismiss_message'),
    link: () => link().url,
    downloads: downloads,
    // The bytes of download `index` as base64 (the tests read them back).
    downloadBase64: async (index) => {
      const bytes = new Uint8Array(await downloads[index].blob.arrayBuffer());
      let binary = '';
      for (let i = 0; i < bytes.length; i += 0x8000) binary += String.fromCharCode.apply(null, bytes.subarray(i, i + 0x8000));
      return btoa(binary);
    },
    renderer: () => Module.gimbalRenderer || '',
  };

  window.Module = {
    canvas: canvas,
    arguments: args,
    preRun: [() => {
      Module.FS.mkdir(uploads);
      if (linkedScene !== null) Module.FS.writeFile(uploads + '/' + linkFile, linkedScene);
    }],
    postRun: [() => {
      fitCanvas();  // emscripten's GLFW set the canvas's size when it made the context
      window.gimbal.ready = true;
      canvas.focus();
    }],
    print: (text) => console.log(text),
    printErr: (text) => console.error(text),
    onAbort: (what) => say('the page stopped: ' + what),
  };
  if (!window.WebAssembly) say('this browser has no WebAssembly: the lab cannot run here');
})();
