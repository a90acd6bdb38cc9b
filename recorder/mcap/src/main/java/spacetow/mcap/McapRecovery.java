package spacetow.mcap;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.channels.SeekableByteChannel;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;

/**
 * Gets every intact data record back from a truncated or damaged file and writes them as a new,
 * valid file, with a report of what was lost.
 *
 * <p>The input is walked record by record. A record whose framing holds but whose content is
 * bad (CRC mismatch, corrupt compression, undecodable fields) is dropped whole and the walk goes
 * on after it. Where framing itself is broken (a length running past the end, an opcode that is
 * not one) the walk moves forward one byte at a time until a record decodes completely again; for
 * an uncompressed chunk cut short this recovers the messages inside it that are whole. A
 * resynchronised Message is accepted only on a channel already recovered, which keeps random
 * bytes from passing for messages. Summary and index records are not copied: the writer rebuilds
 * them from what was recovered. Records after the DataEnd are only used to learn how many
 * messages the original file held (from its Statistics), so a shortfall is reported as a loss.
 */
public final class McapRecovery {
    /**
     * Record types accepted when resynchronising after damage: data records, each of which must
     * decode completely (chunks must decompress and match their CRC). Summary-type records and
     * DataEnd are not, because almost any bytes decode as one of those.
     */
    private static final Set<Integer> RESYNC_OPCODES = Set.of(Opcode.SCHEMA, Opcode.CHANNEL,
            Opcode.MESSAGE, Opcode.CHUNK, Opcode.MESSAGE_INDEX, Opcode.ATTACHMENT, Opcode.METADATA);

    private final SeekableSource source;
    private final McapWriter writer;
    private final Map<String, Long> recovered = new TreeMap<>();
    private final List<String> losses = new ArrayList<>();
    private final List<String> notes = new ArrayList<>();
    private final Map<Integer, Schema> schemas = new LinkedHashMap<>();
    private final Map<Integer, Channel> channels = new LinkedHashMap<>();
    private final Map<Integer, Long> orphans = new TreeMap<>();
    private final Definitions definitions = new Definitions();
    private long bytesLost;
    private long skippedPrivate;
    private boolean headerFound;
    private boolean headerWritten;
    private Statistics originalStatistics;

    private McapRecovery(SeekableSource source, McapWriter writer) {
        this.source = source;
        this.writer = writer;
    }

    /**
     * Recovers {@code input} into {@code output} (left open), written with {@code options}.
     *
     * @return the report; {@link RecoveryReport#nothingRecovered()} means the output holds only
     *     an empty file and should be discarded
     */
    public static RecoveryReport recover(SeekableByteChannel input, OutputStream output, McapWriterOptions options)
            throws IOException {
        return recover(input, output, options, ReadOptions.defaults());
    }

    /**
     * As {@link #recover(SeekableByteChannel, OutputStream, McapWriterOptions)}; records and chunks
     * beyond the limits of {@code limits} are dropped as losses without being read.
     */
    public static RecoveryReport recover(SeekableByteChannel input, OutputStream output, McapWriterOptions options,
            ReadOptions limits) throws IOException {
        McapRecovery recovery = new McapRecovery(new SeekableSource(input, limits), new McapWriter(output, options));
        recovery.run();
        recovery.writer.finish();
        return new RecoveryReport(recovery.recovered, recovery.losses, recovery.notes, recovery.bytesLost,
                recovery.headerFound);
    }

    private void run() throws IOException {
        long size = source.size();
        long position = 8;
        if (size < 8 || !Arrays.equals(source.read(0, Math.min(8, size), "file", "opening magic"), McapWriter.MAGIC)) {
            loss(0, Math.min(8, size), "missing or damaged opening magic");
        }
        boolean dataEnded = false;
        long damagedFrom = -1;
        while (position < size) {
            Attempt attempt = attempt(position, damagedFrom >= 0);
            if (attempt.length() < 0 && damagedFrom < 0 && !dataEnded) {
                salvageCutChunk(position);
            }
            if (attempt.length() < 0) {
                if (damagedFrom < 0) {
                    damagedFrom = position;
                }
                position++;
                continue;
            }
            if (damagedFrom >= 0) {
                damage(damagedFrom, position - damagedFrom, "damaged bytes skipped until the next intact record",
                        dataEnded);
                damagedFrom = -1;
            }
            if (attempt.record() instanceof Footer) {
                break;
            }
            if (attempt.record() instanceof DataEnd) {
                dataEnded = true;
            }
            if (dataEnded) {
                learnSummary(attempt.record());
            } else {
                keep(position, attempt);
            }
            position += attempt.length();
        }
        if (damagedFrom >= 0) {
            damage(damagedFrom, size - damagedFrom, "damaged or truncated bytes at the end of the file", dataEnded);
        }
        if (skippedPrivate > 0) {
            notes.add(skippedPrivate + " records with private opcodes (0x80-0xFF) skipped, as readers do");
        }
        if (!dataEnded) {
            notes.add("no intact DataEnd: the file was cut short or never finished; summary and indexes rebuilt");
        }
        finishHeader();
        orphans.forEach((channel, count) -> losses.add(count + " messages on channel " + channel
                + ", whose Channel record was not recovered"));
        checkAgainstStatistics();
    }

    /** A record that decoded completely (length > 0), or a failure (length -1). */
    private record Attempt(long length, McapRecord record, List<ChunkContents.Entry> contents) {
        static final Attempt FAILED = new Attempt(-1, null, null);
    }

    /**
     * Tries to read a whole, intact record at {@code position}. While resynchronising only record
     * types that can start a data record are accepted, and only Messages on known channels.
     */
    private Attempt attempt(long position, boolean resynchronising) throws IOException {
        long size = source.size();
        if (size - position < RecordCodec.RECORD_PREFIX) {
            return Attempt.FAILED;
        }
        byte[] prefix = source.read(position, RecordCodec.RECORD_PREFIX, "record", "record prefix");
        int opcode = prefix[0] & 0xFF;
        long length = McapStreamReader.littleEndian(prefix, 1);
        if (length < 0 || length > size - position - RecordCodec.RECORD_PREFIX) {
            return Attempt.FAILED;
        }
        if (!Opcode.isKnown(opcode)) {
            // Opcodes 0x80-0xFF are for private records, which readers skip; others are damage.
            if (resynchronising || opcode < 0x80) {
                return Attempt.FAILED;
            }
            skippedPrivate++;
            return new Attempt(RecordCodec.RECORD_PREFIX + length, null, null);
        }
        if (resynchronising && !RESYNC_OPCODES.contains(opcode)) {
            return Attempt.FAILED;
        }
        try {
            source.checkRecordLength(position, opcode, length);
        } catch (McapFormatException e) {
            if (resynchronising) {
                return Attempt.FAILED;
            }
            loss(position, RecordCodec.RECORD_PREFIX + length, Opcode.name(opcode) + " dropped: " + e.getMessage());
            return new Attempt(RecordCodec.RECORD_PREFIX + length, null, null);
        }
        byte[] body = source.read(position + RecordCodec.RECORD_PREFIX, length, Opcode.name(opcode), "record body");
        try {
            McapRecord record = RecordCodec.decode(opcode, new ByteSource(body, 0, body.length, position,
                    Opcode.name(opcode)), true);
            if (resynchronising && record instanceof Message m && !channels.containsKey(m.channelId())) {
                return Attempt.FAILED;
            }
            List<ChunkContents.Entry> contents = null;
            if (record instanceof Chunk chunk) {
                contents = ChunkContents.parse(ChunkCodec.decompress(chunk, position, true, source.maxChunkBytes()), position, true);
            }
            return new Attempt(RecordCodec.RECORD_PREFIX + length, record, contents);
        } catch (McapFormatException e) {
            if (resynchronising) {
                return Attempt.FAILED;
            }
            // Framing is intact, content is not: drop this record whole and carry on after it.
            loss(position, RecordCodec.RECORD_PREFIX + length, Opcode.name(opcode) + " dropped: " + e.getMessage());
            return new Attempt(RecordCodec.RECORD_PREFIX + length, null, null);
        }
    }

    /**
     * A compressed Chunk that runs past the end of the file (a recording cut off while writing
     * it): as much of its records as decodes is expanded and every whole record at its start is
     * kept. The walk then resynchronises after the chunk's start as for any damage, so a chunk
     * whose length field was corrupted rather than cut still lets the records after it be found.
     * (An uncompressed chunk needs none of this: resynchronising finds the records inside it.)
     */
    private void salvageCutChunk(long position) throws IOException {
        long size = source.size();
        if (size - position < RecordCodec.RECORD_PREFIX) {
            return;
        }
        byte[] prefix = source.read(position, RecordCodec.RECORD_PREFIX, "Chunk", "record prefix");
        long length = McapStreamReader.littleEndian(prefix, 1);
        long available = size - position - RecordCodec.RECORD_PREFIX;
        if ((prefix[0] & 0xFF) != Opcode.CHUNK || (length >= 0 && length <= available)
                || available > source.maxChunkBytes()) {
            return;
        }
        byte[] body = source.read(position + RecordCodec.RECORD_PREFIX, available, "Chunk", "cut chunk");
        ByteSource in = new ByteSource(body, 0, body.length, position, "Chunk");
        List<ChunkContents.Entry> entries;
        try {
            in.u64("message_start_time");
            in.u64("message_end_time");
            long uncompressedSize = in.u64("uncompressed_size");
            in.u32("uncompressed_crc");
            Compression compression = Compression.fromWireName(in.string("compression"));
            in.u64("records length");
            if (compression == null || compression == Compression.NONE || uncompressedSize < 0
                    || uncompressedSize > source.maxChunkBytes()) {
                return;
            }
            byte[] records = in.bytes(in.remaining(), "records");
            entries = ChunkContents.parsePrefix(ChunkCodec.expandPrefix(compression, records, (int) uncompressedSize));
        } catch (McapFormatException e) {
            return;
        }
        finishHeader();
        for (ChunkContents.Entry entry : entries) {
            keepData(entry.record(), position);
        }
        losses.add("offset " + position + ": Chunk runs past the end of the file; " + entries.size()
                + " whole records recovered from the start of its records");
    }

    private void keep(long position, Attempt attempt) throws IOException {
        McapRecord record = attempt.record();
        if (record == null) {
            return;
        }
        if (record instanceof Header header) {
            if (!headerWritten) {
                headerFound = true;
                headerWritten = true;
                writer.writeHeader(header);
            }
            return;
        }
        finishHeader();
        if (record instanceof Chunk) {
            for (ChunkContents.Entry entry : attempt.contents()) {
                keepData(entry.record(), position);
            }
        } else {
            keepData(record, position);
        }
    }

    private void keepData(McapRecord record, long offset) throws IOException {
        // A conflicting redefinition cannot be recovered from: which definition the later messages mean is unknowable.
        definitions.learn(record, offset);
        if (record instanceof Schema s) {
            if (s.id() != 0 && schemas.putIfAbsent(s.id(), s) == null) {
                writer.writeSchema(s);
                count("Schema");
            }
        } else if (record instanceof Channel c) {
            if (c.schemaId() != 0 && !schemas.containsKey(c.schemaId())) {
                losses.add("channel " + c.id() + " (" + c.topic() + ") dropped: its schema " + c.schemaId()
                        + " was not recovered");
            } else if (channels.putIfAbsent(c.id(), c) == null) {
                writer.writeChannel(c);
                count("Channel");
            }
        } else if (record instanceof Message m) {
            if (channels.containsKey(m.channelId())) {
                writer.writeMessage(m);
                count("Message");
            } else {
                orphans.merge(m.channelId(), 1L, Long::sum);
            }
        } else if (record instanceof Attachment a) {
            writer.writeAttachment(new Attachment(a.logTime(), a.createTime(), a.name(), a.mediaType(), a.data()));
            count("Attachment");
        } else if (record instanceof Metadata m) {
            writer.writeMetadata(m);
            count("Metadata");
        }
    }

    private void learnSummary(McapRecord record) {
        if (record instanceof Statistics s) {
            originalStatistics = s;
        }
    }

    private void checkAgainstStatistics() {
        if (originalStatistics == null) {
            return;
        }
        long expected = originalStatistics.messageCount();
        long got = recovered.getOrDefault("Message", 0L);
        if (Long.compareUnsigned(got, expected) < 0) {
            losses.add("the file's Statistics count " + Long.toUnsignedString(expected) + " messages; " + got + " recovered");
        }
    }

    /** Makes sure a Header is written before the first data record, inventing an empty one if none was found. */
    private void finishHeader() throws IOException {
        if (!headerWritten) {
            headerWritten = true;
            writer.writeHeader(new Header("", ""));
            losses.add("no intact Header: an empty one was written");
        }
    }

    private void count(String type) {
        recovered.merge(type, 1L, Long::sum);
    }

    /** Damage after the DataEnd costs no data (the summary is rebuilt), so it is a note, not a loss. */
    private void damage(long offset, long length, String what, boolean inSummary) {
        if (inSummary) {
            notes.add("offset " + offset + ", " + length + " bytes of the summary section: " + what + " (rebuilt)");
        } else {
            loss(offset, length, what);
        }
    }

    private void loss(long offset, long length, String what) {
        bytesLost += length;
        losses.add("offset " + offset + ", " + length + " bytes: " + what);
    }
}
