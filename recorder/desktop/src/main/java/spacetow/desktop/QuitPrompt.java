package spacetow.desktop;

import java.awt.BorderLayout;
import java.awt.FlowLayout;
import java.awt.Font;
import java.awt.event.ActionEvent;
import java.awt.event.KeyEvent;
import javax.swing.AbstractAction;
import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JComponent;
import javax.swing.JDialog;
import javax.swing.JFrame;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.KeyStroke;
import javax.swing.SwingConstants;
import javax.swing.WindowConstants;

/**
 * The pause prompt: a modal dialog asking whether to quit. Resume is the default (Enter, Escape, N
 * or closing the dialog); Quit is Q or Y, or its button. The caller has paused the game before
 * showing it, so the game stands still for as long as the question is open.
 */
final class QuitPrompt {
    static final String TITLE = "Paused";

    private QuitPrompt() {
    }

    /** Shows the prompt over {@code owner} and returns true when the player chose to quit. Event thread only. */
    static boolean ask(JFrame owner, String question) {
        JDialog dialog = new JDialog(owner, TITLE, true);
        dialog.setDefaultCloseOperation(WindowConstants.DISPOSE_ON_CLOSE);
        boolean[] quit = {false};
        JButton resume = new JButton("Resume");
        JButton leave = new JButton("Quit");
        resume.addActionListener(e -> dialog.dispose());
        leave.addActionListener(e -> {
            quit[0] = true;
            dialog.dispose();
        });
        JLabel label = new JLabel("<html><b>Paused.</b> " + question + "<br>Q or Y: quit &nbsp; Esc, N or Enter: resume</html>",
                SwingConstants.CENTER);
        label.setFont(label.getFont().deriveFont(Font.PLAIN, 14.0f));
        JPanel buttons = new JPanel(new FlowLayout(FlowLayout.CENTER));
        buttons.add(resume);
        buttons.add(leave);
        JPanel content = new JPanel(new BorderLayout(0, 12));
        content.setBorder(BorderFactory.createEmptyBorder(16, 20, 12, 20));
        content.add(label, BorderLayout.CENTER);
        content.add(buttons, BorderLayout.SOUTH);
        bind(content, "quit", () -> {
            quit[0] = true;
            dialog.dispose();
        }, KeyEvent.VK_Q, KeyEvent.VK_Y);
        bind(content, "resume", dialog::dispose, KeyEvent.VK_ESCAPE, KeyEvent.VK_N);
        dialog.setContentPane(content);
        dialog.getRootPane().setDefaultButton(resume);
        dialog.pack();
        dialog.setLocationRelativeTo(owner);
        dialog.setVisible(true);
        return quit[0];
    }

    private static void bind(JComponent component, String name, Runnable action, int... keys) {
        for (int key : keys) {
            component.getInputMap(JComponent.WHEN_IN_FOCUSED_WINDOW).put(KeyStroke.getKeyStroke(key, 0), name);
        }
        component.getActionMap().put(name, new AbstractAction() {
            private static final long serialVersionUID = 1L;

            @Override
            public void actionPerformed(ActionEvent e) {
                action.run();
            }
        });
    }
}
