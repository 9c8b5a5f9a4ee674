(function () {
  'use strict';
  var table = document.getElementById('objects');
  table.dataset.rows = table.tBodies[0].rows.length;
  document.body.dataset.ready = '1';
})();
