package spacetow.desktop;

import java.io.IOException;
import java.lang.management.ManagementFactory;
import java.lang.management.MemoryPoolMXBean;
import java.lang.management.MemoryType;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import spacetow.mcap.McapIndexedReader;

/**
 * What the viewer's opening and seeking cost on a trace, without a window: the time to open it and
 * show its first update (what {@code spacetow view} does before the window appears), then the time
 * of each seek (to the middle, to 50 updates before the end, back to the start) and the chunks it
 * read, then the peak resident memory of this JVM (VmHWM) and the peak heap in use (the sum of
 * the heap pools' peaks, which may come at different moments). Run by {@code scripts/bench-seek.sh},
 * which compiles it against the jar it measures; uses only what the viewer's model has offered since
 * it first read traces a window at a time, so that older builds can be measured too. Prints one line
 * per figure and passes or fails nothing.
 *
 * <p>Usage: {@code ViewerSeekBench TRACE [UPDATE...]}: the updates to seek to, in order, instead of
 * the middle, 50 before the end and the start.
 */
public final class ViewerSeekBench {
    private ViewerSeekBench() {
    }

    public static void main(String[] args) throws IOException {
        Path file = Path.of(args[0]);
        long started = System.nanoTime();
        McapIndexedReader reader = McapIndexedReader.open(file);
        try (TraceWindows windows = TraceWindows.open(reader)) {
            TracePlayback playback = new TracePlayback(windows);
            playback.seek(1);
            playback.frame("");
            print("open and show update 1", started, reader.chunksRead(), 0);
            long length = playback.length();
            List<Long> targets = new ArrayList<>();
            for (int i = 1; i < args.length; i++) {
                targets.add(Long.parseLong(args[i]));
            }
            for (long target : targets.isEmpty() ? List.of(length / 2, length - 50, 1L) : targets) {
                long chunks = reader.chunksRead();
                long stepped = playback.updatesStepped();
                long start = System.nanoTime();
                playback.seek(target);
                playback.frame("");
                print("seek to update " + target, start, reader.chunksRead() - chunks,
                        playback.updatesStepped() - stepped);
            }
        }
        System.out.printf(Locale.ROOT, "peak RSS %d MB, peak heap in use %d MB (max heap %d MB)%n",
                peakResidentKb() / 1024, peakHeapBytes() >> 20, Runtime.getRuntime().maxMemory() >> 20);
    }

    private static void print(String what, long startNanos, long chunks, long stepped) {
        System.out.printf(Locale.ROOT, "%-28s %8.3f s  %6d chunks read  %6d updates simulated%n", what,
                (System.nanoTime() - startNanos) / 1e9, chunks, stepped);
    }

    /** VmHWM of /proc/self/status: the most resident memory this process has had, in KiB (0 when unknown). */
    private static long peakResidentKb() throws IOException {
        Path status = Path.of("/proc/self/status");
        if (!Files.isReadable(status)) {
            return 0;
        }
        for (String line : Files.readAllLines(status)) {
            if (line.startsWith("VmHWM:")) {
                return Long.parseLong(line.replaceAll("[^0-9]", ""));
            }
        }
        return 0;
    }

    /** The sum of the heap pools' peak usage. */
    private static long peakHeapBytes() {
        long peak = 0;
        for (MemoryPoolMXBean pool : ManagementFactory.getMemoryPoolMXBeans()) {
            if (pool.getType() == MemoryType.HEAP) {
                peak += pool.getPeakUsage().getUsed();
            }
        }
        return peak;
    }
}
