package spacetow.trace;

import spacetow.mcap.Compression;
import spacetow.mcap.McapWriterOptions;

/**
 * How a run is recorded.
 *
 * @param stateEvery a {@code /state} message every this many updates (1 = every update); the last
 *     update is always recorded
 * @param keyframeEvery a {@code /keyframes} message every this many updates; 0 = none
 * @param foxglove also write {@code /foxglove/scene} and {@code /foxglove/log}
 * @param chunkBytes a chunk is closed and written to the file once this many bytes of records
 *     are waiting
 * @param flushSeconds format 2: a message is in the file at most this many seconds of wall time
 *     after it was recorded, so a killed recorder loses at most that much work (format 1
 *     flushes every 10 simulated seconds instead)
 * @param compression chunk compression
 * @param compressionLevel zstd level (-7..22) or lz4 0 = fast, 1..17 = high compression; ignored
 *     without compression. Higher levels cost the writer thread time, never the simulating one,
 *     but a simulation faster than its writer waits for it (docs/trace-format.md, Size)
 * @param formatVersion the trace format written: {@link TraceFormat#VERSION} or
 *     {@link TraceFormat#VERSION_1}
 * @param contacts format 2 only: also write {@code /contacts} (and, with {@code foxglove}, the
 *     contact normals as arrows on {@code /foxglove/contacts})
 * @param indexed format 2: write the chunk and message indexes (16 bytes per message) that let a
 *     reader seek; without them readers read the file from the start (docs/trace-format.md, Size)
 */
public record RecordingOptions(int stateEvery, int keyframeEvery, boolean foxglove, long chunkBytes,
        double flushSeconds, Compression compression, int compressionLevel, int formatVersion,
        boolean contacts, boolean indexed) {
    public static final long DEFAULT_CHUNK_BYTES = 256 * 1024;
    public static final double DEFAULT_FLUSH_SECONDS = 1.0;

    public RecordingOptions {
        if (stateEvery < 1) {
            throw new IllegalArgumentException("state interval must be >= 1 update but was " + stateEvery);
        }
        if (keyframeEvery < 0) {
            throw new IllegalArgumentException("keyframe interval must be >= 0 updates (0 = none) but was " + keyframeEvery);
        }
        if (chunkBytes < 1024 || chunkBytes > (1L << 30)) {
            throw new IllegalArgumentException("chunk size must be from 1024 to 1073741824 bytes but was " + chunkBytes);
        }
        if (!(flushSeconds > 0.0) || !Double.isFinite(flushSeconds)) {
            throw new IllegalArgumentException("flush interval must be > 0 seconds but was " + flushSeconds);
        }
        McapWriterOptions.builder().compression(compression, compressionLevel).build();
        if (formatVersion != TraceFormat.VERSION && formatVersion != TraceFormat.VERSION_1) {
            throw new IllegalArgumentException("trace format version must be " + TraceFormat.VERSION_1 + " or "
                    + TraceFormat.VERSION + " but was " + formatVersion);
        }
        if (contacts && formatVersion != TraceFormat.VERSION) {
            throw new IllegalArgumentException("contacts are recorded only in trace format " + TraceFormat.VERSION
                    + " but the format asked for is " + formatVersion);
        }
    }

    /** Every update, keyframes every 500, no Foxglove channels, 256 KiB chunks or 1 s, zstd level 3, format 2. */
    public static RecordingOptions defaults() {
        return new RecordingOptions(1, TraceFormat.DEFAULT_KEYFRAME_EVERY, false, DEFAULT_CHUNK_BYTES,
                DEFAULT_FLUSH_SECONDS, Compression.ZSTD, defaultLevel(Compression.ZSTD), TraceFormat.VERSION, false, true);
    }

    /** The level a compression is used at unless one is given: zstd 3, lz4 fast. */
    public static int defaultLevel(Compression compression) {
        return compression == Compression.ZSTD ? McapWriterOptions.DEFAULT_ZSTD_LEVEL : 0;
    }

    public RecordingOptions withStateEvery(int n) {
        return new RecordingOptions(n, keyframeEvery, foxglove, chunkBytes, flushSeconds, compression,
                compressionLevel, formatVersion, contacts, indexed);
    }

    public RecordingOptions withKeyframeEvery(int n) {
        return new RecordingOptions(stateEvery, n, foxglove, chunkBytes, flushSeconds, compression,
                compressionLevel, formatVersion, contacts, indexed);
    }

    public RecordingOptions withFoxglove(boolean on) {
        return new RecordingOptions(stateEvery, keyframeEvery, on, chunkBytes, flushSeconds, compression,
                compressionLevel, formatVersion, contacts, indexed);
    }

    public RecordingOptions withFlush(long bytes, double seconds) {
        return new RecordingOptions(stateEvery, keyframeEvery, foxglove, bytes, seconds, compression, compressionLevel,
                formatVersion, contacts, indexed);
    }

    /** {@code value} at its default level ({@link #defaultLevel}). */
    public RecordingOptions withCompression(Compression value) {
        return withCompression(value, defaultLevel(value));
    }

    public RecordingOptions withCompression(Compression value, int level) {
        return new RecordingOptions(stateEvery, keyframeEvery, foxglove, chunkBytes, flushSeconds, value, level,
                formatVersion, contacts, indexed);
    }

    public RecordingOptions withFormatVersion(int version) {
        return new RecordingOptions(stateEvery, keyframeEvery, foxglove, chunkBytes, flushSeconds, compression,
                compressionLevel, version, contacts, indexed);
    }

    public RecordingOptions withContacts(boolean on) {
        return new RecordingOptions(stateEvery, keyframeEvery, foxglove, chunkBytes, flushSeconds, compression,
                compressionLevel, formatVersion, on, indexed);
    }

    public RecordingOptions withIndexes(boolean on) {
        return new RecordingOptions(stateEvery, keyframeEvery, foxglove, chunkBytes, flushSeconds, compression,
                compressionLevel, formatVersion, contacts, on);
    }
}
