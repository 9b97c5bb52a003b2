// node-mavlink's reading of one packet, shared by the test peers: the message's definition name,
// the header, and the fields by their definition names (64-bit integers as numbers).
import { minimal, common } from 'node-mavlink'

export const REGISTRY = { ...minimal.REGISTRY, ...common.REGISTRY }

const plain = v => (typeof v === 'bigint' ? Number(v) : Array.isArray(v) ? v.map(plain) : v)

// {msg, msgid, seq, sysid, compid, fields}, or null for a message node-mavlink does not know.
export function decodePacket(packet) {
  const clazz = REGISTRY[packet.header.msgid]
  if (!clazz) return null
  const data = packet.protocol.data(packet.payload, clazz)
  const fields = {}
  for (const f of clazz.FIELDS) fields[f.source] = plain(data[f.name])
  return { msg: clazz.MSG_NAME, msgid: packet.header.msgid, seq: packet.header.seq,
           sysid: packet.header.sysid, compid: packet.header.compid, fields }
}
