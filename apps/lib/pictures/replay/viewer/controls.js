// The page's controls: play/pause, the timeline, speed, previous/next plan step (with the
// step's operator shown), and the overlay toggles. `view` is main.js's: the player, the
// overlays and a render() that draws and publishes the status.
window.RefineryReplay = window.RefineryReplay || {};
(function (R) {
  'use strict';

  const $ = (id) => document.getElementById(id);

  R.wireControls = function (data, view) {
    const player = view.player;
    const timeline = $('timeline');
    const play = $('play');
    const speed = $('speed');
    timeline.max = String(player.duration);
    timeline.step = 'any';  // so that the slider reaches the exact end
    view.playing = false;

    function showOperator() {
      const i = player.stepAt(player.time());
      const n = data.steps.length;
      $('operator').textContent = n === 0
        ? (data.solved ? 'no motion' : 'not solved: ' + data.status + ' ' + data.message)
        : 'step ' + (i + 1) + '/' + n + ': ' + data.steps[Math.max(i, 0)].action;
      $('clock').textContent = player.time().toFixed(2) + ' / ' + player.duration.toFixed(2) + ' s';
    }

    view.seek = function (t) {
      player.setTime(t);
      timeline.value = String(player.time());
      showOperator();
      view.render();
    };
    view.setPlaying = function (on) {
      view.playing = on && player.duration > 0;
      if (view.playing && player.time() >= player.duration) view.seek(0);
      play.textContent = view.playing ? 'Pause' : 'Play';
    };
    view.speed = () => Number(speed.value);

    timeline.addEventListener('input', () => { view.setPlaying(false); view.seek(Number(timeline.value)); });
    play.addEventListener('click', () => view.setPlaying(!view.playing));
    function jump(delta) {
      view.setPlaying(false);
      const i = player.stepAt(player.time() + (delta < 0 ? -1e-3 : 0));
      // Previous: the start of the step we are in, or of the one before when at its start.
      let target = Math.min(Math.max(i + delta, 0), data.steps.length - 1);
      if (delta < 0 && i >= 0 && player.time() > data.steps[i].start + 1e-3) target = i;
      if (target >= 0) view.seek(data.steps[target].start);
      if (delta > 0 && i === data.steps.length - 1) view.seek(player.duration);
    }
    $('prev-step').addEventListener('click', () => jump(-1));
    $('next-step').addEventListener('click', () => jump(1));
    document.addEventListener('keydown', (e) => {
      if (e.target.tagName === 'SELECT' || (e.target.tagName === 'INPUT' && e.target.type !== 'checkbox')) return;
      if (e.key === ' ') { view.setPlaying(!view.playing); e.preventDefault(); }
      if (e.key === 'PageUp') jump(-1);
      if (e.key === 'PageDown') jump(1);
    });

    const overlays = view.overlays;
    const showFinal = $('show-final');
    const showRejected = $('show-rejected');
    const showDensity = $('show-density');
    const densityType = $('density-type');
    showFinal.addEventListener('change', () => { overlays.showFinal(showFinal.checked); view.render(); });
    showRejected.addEventListener('change', () => { overlays.showRejected(showRejected.checked); view.render(); });
    for (const type of overlays.densityTypes) densityType.add(new Option(type, type));
    if (overlays.densityTypes.length === 0) {
      densityType.add(new Option('(no learned sampler in this run)', ''));
      showDensity.disabled = densityType.disabled = true;
    }
    const updateDensity = () => {
      overlays.showDensity(showDensity.checked ? densityType.value : null);
      view.render();
    };
    showDensity.addEventListener('change', updateDensity);
    densityType.addEventListener('change', updateDensity);

    const key = $('reason-key');
    for (const reason of Object.keys(R.reasonColors)) {
      const n = overlays.reasonCounts[reason] || 0;
      if (n === 0) continue;
      const swatch = document.createElement('span');
      swatch.className = 'swatch';
      swatch.style.background = '#' + R.reasonColors[reason].toString(16).padStart(6, '0');
      key.append(swatch, R.reasonNames[reason] + ' ' + n);
    }
    if (data.samples.rejected.length === 0) key.textContent = '(none)';
    $('title-main').textContent = data.title;
    $('title-sub').textContent = data.subtitle;
    showOperator();
  };
})(window.RefineryReplay);
