#!/usr/bin/env node
// Fly an AR.Drone 2.0 (or the gesture-daemon simulator) with node-ar-drone, a client this project
// did not write: read navdata, take off, move forward, record the video, land.
//
// Owns: driving node-ar-drone's public Client through one short flight and printing a JSON summary
// on stdout (one line). Must not: speak the protocol itself; every byte on the wire comes from
// node-ar-drone. The only help it gives the library is per-channel ports: node-ar-drone takes one
// `port` option per object, so the client gets its own UdpControl (AT) and UdpNavdataStream
// (navdata) objects, and the Client's own `port` option becomes getVideoStream()'s video port.
//
// Usage: node fly.js --host 127.0.0.1 --at 5556 --navdata 5554 --video 5555 --out video.pave
//        [--forward-s 1] [--hover-s 2] [--timeout-s 40] [--log-datagrams 12]
// Exit 0 when the whole flight happened, 1 otherwise (the summary then says why in "error");
// 2 on bad arguments.

'use strict';

var fs = require('fs');
var dgram = require('dgram');
var arDrone = require('ar-drone');
var PaVEParser = require('ar-drone/lib/video/PaVEParser');

var ARGS = {
  '--host': 'host', '--at': 'at', '--navdata': 'navdata', '--video': 'video', '--out': 'out',
  '--forward-s': 'forwardS', '--hover-s': 'hoverS', '--timeout-s': 'timeoutS',
  '--log-datagrams': 'logDatagrams',
};

function parseArgs(argv) {
  var opts = {
    host: '127.0.0.1', at: 5556, navdata: 5554, video: 5555, out: 'video.pave',
    forwardS: 1, hoverS: 2, timeoutS: 40, logDatagrams: 12,
  };
  for (var i = 2; i < argv.length; i += 2) {
    var key = ARGS[argv[i]];
    if (!key || i + 1 >= argv.length) {
      throw new Error('bad argument: ' + argv[i]);
    }
    var value = argv[i + 1];
    if (key === 'host' || key === 'out') {
      opts[key] = value;
    } else {
      opts[key] = Number(value);
      if (!isFinite(opts[key])) {
        throw new Error('not a number: ' + argv[i] + ' ' + value);
      }
    }
  }
  return opts;
}

var opts;
try {
  opts = parseArgs(process.argv);
} catch (err) {
  process.stderr.write('fly.js: ' + err.message + '\n');
  process.exit(2);
}

var summary = {
  navdata_packets: 0,        // 'navdata' events (node drops out-of-order and unparsable packets)
  navdata_demo_packets: 0,   // ... of which carried the demo option
  config_ack: null,          // 'ok' when our CONFIG's ACK came back through node's ACK flow
  control_states: [],        // node's decoding of demo.ctrl_state, consecutive duplicates folded
  events: [],                // node's takeoff/hovering/flying/landing/landed events, in order
  max_altitude_m: null,
  battery_pct: null,
  video_bytes: 0,            // raw getVideoStream() bytes, all written to --out
  video_frames: 0,           // frames node's own PaVEParser found in them
  video_idr_frames: 0,
  video_sizes: [],
  video_parse_errors: 0,
  video_h264_bytes: 0,
  at_datagrams: 0,
  at_sample: [],             // the first AT datagrams node-ar-drone sent, as text
  error: null,
};

var client = null;
var videoFile = null;
var finished = false;

function finish(error) {
  if (finished) {
    return;
  }
  finished = true;
  summary.error = error ? String(error) : null;
  var done = function () {
    process.stdout.write(JSON.stringify(summary) + '\n', function () {
      process.exit(error ? 1 : 0);
    });
  };
  if (videoFile) {
    videoFile.end(done);
  } else {
    done();
  }
}

// The AT socket is an ordinary dgram socket handed to node-ar-drone's UdpControl; the wrapper only
// notes what goes out. It is bound before use: an unbound dgram socket binds on its first send and
// replays that send through socket.send, which would note it twice.
var atSocket = dgram.createSocket('udp4');
var realSend = atSocket.send;
atSocket.send = function (buffer) {
  summary.at_datagrams += 1;
  if (summary.at_sample.length < opts.logDatagrams) {
    summary.at_sample.push(buffer.toString('latin1'));
  }
  return realSend.apply(atSocket, arguments);
};

function whenTrue(predicate, cb) {
  var timer = setInterval(function () {
    if (predicate()) {
      clearInterval(timer);
      cb();
    }
  }, 20);
}

function onNavdata(nav) {
  summary.navdata_packets += 1;
  if (!nav.demo) {
    return;
  }
  summary.navdata_demo_packets += 1;
  var states = summary.control_states;
  if (states[states.length - 1] !== nav.demo.controlState) {
    states.push(nav.demo.controlState);
  }
  var alt = nav.demo.altitudeMeters;
  if (summary.max_altitude_m === null || alt > summary.max_altitude_m) {
    summary.max_altitude_m = alt;
  }
  summary.battery_pct = nav.demo.batteryPercentage;
}

function startVideo() {
  videoFile = fs.createWriteStream(opts.out);
  var parser = new PaVEParser();
  parser.on('data', function (frame) {
    summary.video_frames += 1;
    summary.video_h264_bytes += frame.payload.length;
    if (frame.frame_type === 1) {
      summary.video_idr_frames += 1;
    }
    var size = frame.display_width + 'x' + frame.display_height;
    if (summary.video_sizes.indexOf(size) < 0) {
      summary.video_sizes.push(size);
    }
  });
  parser.on('error', function () {
    summary.video_parse_errors += 1;
  });
  client.getVideoStream().on('data', function (chunk) {
    if (finished) {
      return;
    }
    summary.video_bytes += chunk.length;
    videoFile.write(chunk);
    parser.write(chunk);
  });
}

function fly() {
  client = arDrone.createClient({
    ip: opts.host,
    port: opts.video, // only getVideoStream()'s TcpVideoStream reads the Client's own options
    // TcpVideoStream gives up on a connection after 1 s without bytes (its default `timeout`) and
    // reconnects; the simulator starts a new camera and encoder per connection, which on a loaded
    // 2-core test machine can take longer than that. A real drone streams at once.
    timeout: 5000,
    udpControl: new arDrone.UdpControl({ ip: opts.host, port: opts.at, socket: atSocket }),
    udpNavdataStream: new arDrone.UdpNavdataStream({ ip: opts.host, port: opts.navdata }),
  });
  setTimeout(function () {
    finish('timeout after ' + opts.timeoutS + ' s');
  }, opts.timeoutS * 1000).unref();

  client.on('navdata', onNavdata);
  ['takeoff', 'hovering', 'flying', 'landing', 'landed'].forEach(function (name) {
    client.on(name, function () {
      summary.events.push(name);
    });
  });
  client.on('error', function (err) {
    // node-ar-drone reports navdata it cannot parse here: that is an interop failure.
    finish('client error: ' + err.message);
  });

  // 1. Demo navdata. createClient's resume() already queued CTRL 5,0 and CONFIG
  //    general:navdata_demo TRUE; this second CONFIG checks node's ACK handshake end to end.
  client.config('general:navdata_demo', 'TRUE', function (err) {
    summary.config_ack = err ? err.message : 'ok';
  });
  whenTrue(function () {
    return summary.navdata_demo_packets > 0 && summary.config_ack !== null;
  }, function () {
    if (summary.config_ack !== 'ok') {
      finish('CONFIG general:navdata_demo not acknowledged: ' + summary.config_ack);
      return;
    }
    startVideo();
    // 2. Take off; node calls back on the first `hovering` event.
    client.takeoff(function () {
      // 3. Forward (nose down) for a moment, then hover and keep recording.
      client.front(0.3);
      setTimeout(function () {
        client.stop();
        setTimeout(function () {
          // 4. Land; node calls back on `landed`.
          client.land(function () {
            finish(null);
          });
        }, opts.hoverS * 1000);
      }, opts.forwardS * 1000);
    });
  });
}

atSocket.bind(0, fly);
