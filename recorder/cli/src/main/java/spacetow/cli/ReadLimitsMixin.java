package spacetow.cli;

import java.util.Locale;
import picocli.CommandLine.Option;
import spacetow.input.Echo;
import spacetow.mcap.McapFormatException;
import spacetow.mcap.ReadOptions;

/**
 * {@code --max-chunk-size}, for every command that reads MCAP files: how far one chunk of a file
 * may expand. The limit bounds the memory a file can make a command use (docs/mcap.md, "Limits");
 * raising it is for trusted files from writers that make very large chunks.
 */
public final class ReadLimitsMixin {
    private static final long KIB = 1024;

    @Option(names = "--max-chunk-size", paramLabel = "SIZE",
            description = "Refuse files with a chunk that expands past SIZE bytes (suffixes KiB, MiB, GiB; default 64MiB,"
                    + " at most 2047MiB): a bound on the memory one file can take.")
    String maxChunkSize;

    /** Read options with the chunk limit given, or the default. */
    public ReadOptions readOptions() {
        return maxChunkSize == null ? ReadOptions.defaults() : ReadOptions.defaults().withMaxChunkBytes(bytes(maxChunkSize));
    }

    /** What to tell the user after {@code e}: how to raise the limit when it is what refused the file. */
    public static String hint(McapFormatException e) {
        return e.expected().contains("the chunk limit")
                ? " (a limit on memory; for a trusted file raise it with --max-chunk-size)" : "";
    }

    private static long bytes(String text) {
        String t = text.trim().toLowerCase(Locale.ROOT);
        long unit = 1;
        for (String[] suffix : new String[][] {{"gib", "3"}, {"mib", "2"}, {"kib", "1"}}) {
            if (t.endsWith(suffix[0])) {
                unit = (long) Math.pow(KIB, Integer.parseInt(suffix[1]));
                t = t.substring(0, t.length() - suffix[0].length()).trim();
                break;
            }
        }
        long limit = ReadOptions.MAX_CHUNK_BYTES;
        try {
            long value = Long.parseLong(t);
            if (value >= 1 && value <= limit / unit) {
                return value * unit;
            }
        } catch (NumberFormatException e) {
            // reported below
        }
        throw new UserInputException("--max-chunk-size must be a size from 1 to " + limit + " bytes (e.g. 256MiB) but was "
                + Echo.quote(text));
    }
}
