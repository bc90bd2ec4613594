# names are printable UTF-8: a tab (or any control character) is not
cables:
  - name: "hose\tleft"
    length: 2
    radius: 0.01
    youngs_modulus: 1.0e9
    attachments: [{position: [0, 0, 0]}, {position: [1, 0, 0]}]
