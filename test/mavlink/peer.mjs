// An independent MAVLink 2 peer for test_node_mavlink.py: node-mavlink (npm, not our code).
//   node peer.mjs decode   hex frames on stdin -> one JSON line per valid frame
//                          {msg, msgid, seq, sysid, compid, fields (by definition name)},
//                          then {"counters": {valid, invalid, unknown}}
//   node peer.mjs encode   JSON lines {msg, seq, sysid, compid, fields} on stdin -> hex frames
import { Readable } from 'node:stream'
import { createInterface } from 'node:readline'
import { MavLinkPacketSplitter, MavLinkPacketParser, MavLinkProtocolV2 } from 'node-mavlink'
import { REGISTRY, decodePacket } from './decode.mjs'

const BY_NAME = Object.fromEntries(Object.values(REGISTRY).map(c => [c.MSG_NAME, c]))

async function readAll() {
  const chunks = []
  for await (const c of process.stdin) chunks.push(c)
  return Buffer.concat(chunks).toString()
}

async function decode() {
  const hex = (await readAll()).replace(/\s+/g, '')
  const splitter = new MavLinkPacketSplitter()
  const parser = splitter.pipe(new MavLinkPacketParser())
  const out = []
  parser.on('data', packet => {
    const d = decodePacket(packet)
    if (d) out.push(d)
  })
  const done = new Promise(resolve => parser.on('end', resolve))
  Readable.from([Buffer.from(hex, 'hex')]).pipe(splitter)
  await done
  for (const o of out) console.log(JSON.stringify(o))
  console.log(JSON.stringify({ counters: { valid: splitter.validPackages, invalid: splitter.invalidPackages,
                                           unknown: splitter.unknownPackagesCount } }))
}

async function encode() {
  const rl = createInterface({ input: process.stdin })
  for await (const line of rl) {
    if (!line.trim()) continue
    const j = JSON.parse(line)
    const clazz = BY_NAME[j.msg]
    if (!clazz) throw new Error('unknown message ' + j.msg)
    const msg = new clazz()
    for (const f of clazz.FIELDS) {
      if (!(f.source in (j.fields || {}))) continue
      const v = j.fields[f.source]
      msg[f.name] = f.type.startsWith('uint64_t') || f.type.startsWith('int64_t') ? BigInt(v) : v
    }
    const protocol = new MavLinkProtocolV2(j.sysid ?? 1, j.compid ?? 1)
    console.log(protocol.serialize(msg, j.seq ?? 0).toString('hex'))
  }
}

const cmd = process.argv[2]
if (cmd === 'decode') await decode()
else if (cmd === 'encode') await encode()
else { console.error('usage: node peer.mjs decode|encode'); process.exit(2) }
