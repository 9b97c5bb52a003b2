// A PX4-like MAVLink 2 peer on UDP for test_px4_bridge.py, built on node-mavlink (npm, an
// implementation independent of ours). It streams what a PX4 v1.14 autopilot streams to an
// offboard computer (HEARTBEAT 1 Hz with its arming and mode, HIGHRES_IMU 100 Hz,
// ATTITUDE_QUATERNION and ODOMETRY 50 Hz; node-mavlink has no ESC_STATUS), keeps MC_*RATE_K and
// answers PARAM_REQUEST_READ and PARAM_SET with PARAM_VALUE, and COMMAND_LONG (arm, set mode,
// land) with COMMAND_ACK. Every frame it receives is decoded by node-mavlink (its CRC checked)
// and written as one JSON line to --log; the splitter's counters are written on exit.
//   node px4_peer.mjs --port P --bridge-port B --log FILE
// Commands on stdin, one per line: "silent" (send nothing), "resume", "garbage" (a corrupted frame
// and stray bytes), "refuse NAME" (answer writes of NAME with the value kept), "accept NAME", "exit"; each is
// acknowledged in the log ({"ack": command}) once in force.
import dgram from 'node:dgram'
import fs from 'node:fs'
import { createInterface } from 'node:readline'
import { MavLinkPacketSplitter, MavLinkPacketParser, MavLinkProtocolV2, minimal, common } from 'node-mavlink'
import { decodePacket } from './decode.mjs'

const arg = name => { const i = process.argv.indexOf(name); return i > 0 ? process.argv[i + 1] : undefined }
const port = Number(arg('--port')), bridgePort = Number(arg('--bridge-port'))
const log = fs.openSync(arg('--log'), 'w')

const protocol = new MavLinkProtocolV2(1, 1)  // PX4: system 1, MAV_COMP_ID_AUTOPILOT1
let seq = 0, silent = false
const refused = new Set()
const params = { MC_ROLLRATE_K: 1.0, MC_PITCHRATE_K: 1.0, MC_YAWRATE_K: 1.0 }
let armed = false, mainMode = 1  // PX4 custom main mode: 1 manual, 6 offboard
const t0 = process.hrtime.bigint()
const usec = () => (process.hrtime.bigint() - t0) / 1000n

const sock = dgram.createSocket('udp4')
const send = msg => {
  if (silent) return
  sock.send(protocol.serialize(msg, seq++ & 0xff), bridgePort, '127.0.0.1')
}

function paramValue(id) {
  const m = new common.ParamValue()
  m.paramId = id; m.paramValue = params[id]; m.paramType = 9; m.paramCount = 3
  m.paramIndex = Object.keys(params).indexOf(id)
  send(m)
}

const splitter = new MavLinkPacketSplitter()
const parser = splitter.pipe(new MavLinkPacketParser())
parser.on('data', packet => {
  const d = decodePacket(packet)
  if (!d) return
  const { msg, fields } = d
  fs.writeSync(log, JSON.stringify({ t: Number(usec()) / 1e6, ...d }) + '\n')
  if (msg === 'PARAM_REQUEST_READ' && fields.param_id in params) {
    paramValue(fields.param_id)
  } else if (msg === 'PARAM_SET' && fields.param_id in params) {
    if (!refused.has(fields.param_id)) params[fields.param_id] = fields.param_value
    paramValue(fields.param_id)
  } else if (msg === 'COMMAND_LONG') {
    if (fields.command === 400) armed = fields.param1 > 0.5
    if (fields.command === 176) mainMode = fields.param2
    if (fields.command === 21) mainMode = 4  // AUTO (land)
    const ack = new common.CommandAck()
    ack.command = fields.command; ack.result = 0
    send(ack)
  }
})
sock.on('message', buf => splitter.write(buf))
sock.bind(port, '127.0.0.1')

function heartbeat() {
  const m = new minimal.Heartbeat()
  m.type = 2; m.autopilot = 12; m.systemStatus = 4; m.mavlinkVersion = 3
  m.baseMode = (armed ? 128 : 0) | 1; m.customMode = mainMode << 16
  send(m)
}
function imu() {
  const m = new common.HighresImu()
  m.timeUsec = usec(); m.xacc = 0.1; m.yacc = 0.2; m.zacc = -9.8; m.xgyro = 0.01; m.ygyro = 0.02; m.zgyro = 0.03
  m.fieldsUpdated = 0x3f
  send(m)
}
// Level, nose north (NED yaw 0): ENU yaw +90 deg.
function attitudeAndOdometry() {
  const a = new common.AttitudeQuaternion()
  a.timeBootMs = Number(usec() / 1000n); a.q1 = 1; a.q2 = 0; a.q3 = 0; a.q4 = 0; a.rollspeed = 0.5
  a.reprOffsetQ = [0, 0, 0, 0]
  send(a)
  const o = new common.Odometry()
  o.timeUsec = usec(); o.frameId = 1; o.childFrameId = 12; o.x = 1.0; o.y = 2.0; o.z = -3.0
  o.q = [1, 0, 0, 0]; o.vx = 0.5; o.vy = -0.5; o.vz = 0.25
  o.poseCovariance = [NaN, ...Array(20).fill(0)]; o.velocityCovariance = [NaN, ...Array(20).fill(0)]
  o.estimatorType = 2
  send(o)
}
const timers = [setInterval(heartbeat, 1000), setInterval(imu, 10), setInterval(attitudeAndOdometry, 20)]
heartbeat()

function exit() {
  timers.forEach(clearInterval)
  fs.writeSync(log, JSON.stringify({ counters: { valid: splitter.validPackages, invalid: splitter.invalidPackages,
                                                 unknown: splitter.unknownPackagesCount }, params }) + '\n')
  fs.closeSync(log)
  sock.close()
  process.exit(0)
}
process.on('SIGTERM', exit)
process.on('SIGINT', exit)
for await (const line of createInterface({ input: process.stdin })) {
  const [cmd, name] = line.trim().split(/\s+/)
  if (cmd === 'silent') silent = true
  else if (cmd === 'resume') silent = false
  else if (cmd === 'refuse') refused.add(name)
  else if (cmd === 'accept') refused.delete(name)
  else if (cmd === 'exit') exit()
  else if (cmd === 'garbage') {
    const hb = new minimal.Heartbeat()
    hb.type = 2; hb.autopilot = 12; hb.customMode = mainMode << 16
    const bad = Buffer.from(protocol.serialize(hb, seq++ & 0xff))
    bad[bad.length - 1] ^= 0xff  // CRC error
    sock.send(Buffer.concat([Buffer.from([0x00, 0x13, 0x37]), bad]), bridgePort, '127.0.0.1')
  }
  fs.writeSync(log, JSON.stringify({ ack: line.trim() }) + '\n')
}
