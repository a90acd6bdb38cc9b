package spacetow.cli.mcap;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import java.util.Map;
import java.util.TreeMap;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import spacetow.cli.ExitCode;
import spacetow.cli.ReadLimitsMixin;
import spacetow.mcap.Channel;
import spacetow.mcap.ChunkIndex;
import spacetow.mcap.McapIndexedReader;
import spacetow.mcap.MessageCursor;
import spacetow.mcap.MessageQuery;
import spacetow.mcap.MessageView;
import spacetow.mcap.Schema;
import spacetow.mcap.Statistics;
import spacetow.mcap.Summary;

/** {@code spacetow mcap info FILE}: what a file holds, from its summary (or a scan when it has none). */
@Command(name = "info", mixinStandardHelpOptions = true, description = "Print library, profile, message count, duration, start and end, chunks and "
        + "compression, and per-channel message counts and rates.")
final class McapInfoCommand implements Callable<Integer> {
    @Mixin
    ReadLimitsMixin limits;

    @Parameters(index = "0", paramLabel = "FILE", description = "The MCAP file.")
    Path file;

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() throws IOException {
        PrintWriter out = spec.commandLine().getOut();
        try (McapIndexedReader reader = CliFiles.openIndexed(file, limits.readOptions())) {
            Figures figures = figures(reader);
            Summary summary = reader.summary();
            out.println("file:        " + file + " (" + Files.size(file) + " bytes)");
            out.println("library:     " + reader.header().library());
            out.println("profile:     " + reader.header().profile());
            out.println("messages:    " + figures.messages);
            out.println("duration:    " + seconds(figures.messages == 0 ? 0 : figures.end - figures.start) + " s");
            out.println("start:       " + time(figures.start));
            out.println("end:         " + time(figures.end));
            out.println("chunks:      " + chunkLine(summary));
            out.println("attachments: " + summary.attachmentIndexes().size());
            out.println("metadata:    " + summary.metadataIndexes().size());
            out.println("channels:    " + summary.channels().size());
            double duration = (figures.end - figures.start) / 1e9;
            for (Channel channel : summary.channels().values()) {
                long count = figures.perChannel.getOrDefault(channel.id(), 0L);
                Schema schema = summary.schemas().get(channel.schemaId());
                String rate = duration > 0 ? String.format(Locale.ROOT, "%.2f Hz", count / duration) : "-";
                out.println(String.format(Locale.ROOT, "  (%d) %-24s %8d msgs (%s) : %s [%s]", channel.id(),
                        channel.topic(), count, rate, schema == null ? "no schema" : schema.name(),
                        channel.messageEncoding()));
            }
        } catch (IOException e) {
            throw CliFiles.error(file, e);
        }
        return ExitCode.OK;
    }

    /** Message count, time range and per-channel counts: from Statistics, or by reading every message. */
    private static Figures figures(McapIndexedReader reader) throws IOException {
        Figures figures = new Figures();
        Statistics statistics = reader.statistics();
        if (statistics != null) {
            figures.messages = statistics.messageCount();
            figures.start = statistics.messageStartTime();
            figures.end = statistics.messageEndTime();
            figures.perChannel.putAll(statistics.channelMessageCounts());
            return figures;
        }
        MessageCursor cursor = reader.messages(MessageQuery.all());
        for (MessageView view = cursor.next(); view != null; view = cursor.next()) {
            long time = view.message().logTime();
            if (figures.messages == 0) {
                figures.start = time;
            }
            figures.end = time;
            figures.messages++;
            figures.perChannel.merge(view.channel().id(), 1L, Long::sum);
        }
        return figures;
    }

    private static String chunkLine(Summary summary) {
        if (summary.chunkIndexes().isEmpty()) {
            return "0";
        }
        Map<String, Integer> byCompression = new TreeMap<>();
        long compressed = 0;
        long uncompressed = 0;
        for (ChunkIndex chunk : summary.chunkIndexes()) {
            byCompression.merge(chunk.compression().isEmpty() ? "none" : chunk.compression(), 1, Integer::sum);
            compressed += chunk.compressedSize();
            uncompressed += chunk.uncompressedSize();
        }
        return String.format(Locale.ROOT, "%d %s, %d bytes compressed, %d uncompressed (ratio %.2f)",
                summary.chunkIndexes().size(), byCompression, compressed, uncompressed,
                compressed == 0 ? 1.0 : (double) uncompressed / compressed);
    }

    static String seconds(long nanos) {
        return Long.toUnsignedString(nanos / 1_000_000_000L) + "." + String.format(Locale.ROOT, "%09d", nanos % 1_000_000_000L);
    }

    private static String time(long nanos) {
        return seconds(nanos) + " (" + Long.toUnsignedString(nanos) + " ns)";
    }

    /** What the info lines show. */
    private static final class Figures {
        long messages;
        long start;
        long end;
        final Map<Integer, Long> perChannel = new TreeMap<>();
    }
}
