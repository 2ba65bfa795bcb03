window.onerror = function (message, source, line, column) {
  var b = document.body || document.documentElement;
  var prev = b.getAttribute('data-errors') || '';
  var text = String(message) + ' (line ' + line + ':' + column + ')';
  b.setAttribute('data-errors', prev ? prev + ' | ' + text : text);
};
window.addEventListener('unhandledrejection', function (e) { window.onerror(String(e.reason), '', 0, 0); });
